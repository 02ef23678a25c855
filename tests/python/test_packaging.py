"""The package installed the ways docs/python.md ("Installing") gives: `pip install .` from the
source tree, offline, with the module of the existing CMake build; `cmake --install` into a
prefix's site-packages. Each is imported in a fresh interpreter from a scratch directory and
answers; the typed example passes `mypy --strict` against the stubs. Everything is written
under pytest's temporary directories (pip with no cache, mypy's cache there too)."""

import importlib.util
import os
import pathlib
import subprocess
import sys

import pytest

import regrasp

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = os.environ.get("REGRASP_TEST_BUILD_DIR")
needs_build = pytest.mark.skipif(not BUILD, reason="REGRASP_TEST_BUILD_DIR names no CMake build (ctest sets it)")
IMPORT = ("import regrasp; print(regrasp.__file__); print(regrasp.__version__); "
          "print(regrasp.check_grasp('P1', {'factor': 25}, [0.1, 0.35, 0.55, 0.8])['verdict'])")


def imported_from(site, cwd):
    """regrasp.__file__, __version__ and a verdict, imported with only `site` added to the path."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"} | {"PYTHONPATH": str(site)}
    run = subprocess.run([sys.executable, "-c", IMPORT], env=env, cwd=cwd, capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    file, version, verdict = run.stdout.split()
    return pathlib.Path(file), version, verdict


def pip(*args):
    if importlib.util.find_spec("pip") is None:
        pytest.skip("pip is not installed for this interpreter (Debian's python3-pip; scripts/install-deps.sh)")
    return subprocess.run([sys.executable, "-m", "pip", "--disable-pip-version-check", "--no-cache-dir", *args],
                          capture_output=True, text=True, check=False)


@needs_build
@pytest.mark.parametrize("isolation", [[], ["--no-build-isolation"]], ids=["isolated", "no-build-isolation"])
def test_pip_installs_from_the_source_tree_offline(tmp_path, isolation):
    site = tmp_path / "site"
    run = pip("install", "--no-index", *isolation, "--target", str(site), "--config-settings", f"build-dir={BUILD}", str(ROOT))
    assert run.returncode == 0, run.stdout + run.stderr
    file, version, verdict = imported_from(site, tmp_path)
    assert file == site / "regrasp" / "__init__.py"
    assert (version, verdict) == (regrasp.__version__, "valid")
    for typed in ("py.typed", "__init__.pyi", "answers.py", "strategies.pyi"):
        assert (site / "regrasp" / typed).is_file(), typed
    assert len(list(site.glob("regrasp-*.dist-info/RECORD"))) == 1


@needs_build
def test_pip_names_a_build_without_the_module(tmp_path):
    empty = tmp_path / "build"
    empty.mkdir()
    run = pip("install", "--no-index", "--no-build-isolation", "--target", str(tmp_path / "site"), "--config-settings",
              f"build-dir={empty}", str(ROOT))
    assert run.returncode != 0
    assert "has no Python module built for" in run.stdout + run.stderr
    assert not (tmp_path / "site").exists()


@needs_build
def test_cmake_install_puts_the_package_in_the_prefixs_site_packages(tmp_path):
    prefix = tmp_path / "prefix"
    run = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix), "--component", "python"],
                         capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    file, version, verdict = imported_from(site, tmp_path)
    assert file == site / "regrasp" / "__init__.py"
    assert (version, verdict) == (regrasp.__version__, "valid")
    assert (site / "regrasp" / "py.typed").is_file()


def test_the_typed_example_passes_mypy_strict_and_runs(tmp_path):
    example = ROOT / "examples" / "python" / "use" / "typed_example.py"
    # Run as a file from anywhere: its own directory holds no package to shadow the one imported.
    run = subprocess.run([sys.executable, str(example)], cwd=tmp_path, capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split("\n")[0] == f"{regrasp.__version__} True"
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed for this interpreter (Debian's mypy; scripts/install-deps.sh)")
    package_root = pathlib.Path(regrasp.__file__).parents[1]
    env = os.environ | {"MYPYPATH": str(package_root)}
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path / "mypy"), str(example)],
                         env=env, capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    # The package's own stubs and typed module, strictly.
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path / "mypy"), "-p",
                          "regrasp"], env=env, capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    # And a wrong use is caught: a grasp answer has no "witness".
    wrong = tmp_path / "wrong.py"
    wrong.write_text("import regrasp\n"
                     "a = regrasp.check_grasp('P1', {'factor': 25}, [0.1, 0.35, 0.55, 0.8])\n"
                     "print(a['witness'])\n")
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path / "mypy"), str(wrong)],
                         env=env, capture_output=True, text=True, check=False)
    assert run.returncode == 1 and '"GraspAnswer" has no key "witness"' in run.stdout, run.stdout
