"""The build backend of `pip install .` (PEP 517; docs/python.md, "Installing").

It needs nothing from the network, not even setuptools: the wheel is the package (the C++ module
`_regrasp`, the Python files and their type stubs) zipped with its metadata. The Python files are the source tree's; the module comes from a CMake build: either one that
exists, named by the config setting
`build-dir` (`pip install . --config-settings build-dir=build/release`) or the variable
REGRASP_BUILD_DIR, or else a fresh Release build of the module alone in a temporary directory
(a few minutes on two cores). Either way the module must be built for the interpreter pip runs.
"""

import base64
import hashlib
import importlib.machinery
import os
import re
import subprocess
import sys
import sysconfig
import tempfile
import zipfile
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]
PYTHON_FILES = ("__init__.py", "answers.py", "__init__.pyi", "strategies.py", "strategies.pyi", "_regrasp.pyi", "py.typed")


def _version():
    # The project's version, as `regrasp --version` prints it (CMakeLists.txt's project()).
    text = (SOURCE / "CMakeLists.txt").read_text()
    return re.search(r"project\(regrasp VERSION ([0-9.]+)", text).group(1)


def _tag():
    python = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = re.sub(r"[-.]", "_", sysconfig.get_platform())
    return f"{python}-{python}-{platform}"


def _module_in(build):
    suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
    module = Path(build) / "python" / "regrasp" / f"_regrasp{suffix}"
    if not module.is_file():
        raise RuntimeError(f"{module} does not exist: the build directory {build} has no Python module built for "
                           f"{sys.executable} (build it with `cmake --build {build}`, and configure it with "
                           f"-DPython_EXECUTABLE={sys.executable} for this interpreter)")
    return module


def _fresh_build(build):
    configure = ["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                 "-DREGRASP_BUILD_TESTS=OFF", "-DREGRASP_BUILD_BENCHMARKS=OFF", f"-DPython_EXECUTABLE={sys.executable}"]
    subprocess.run(configure, check=True, stdout=sys.stderr)
    subprocess.run(["cmake", "--build", str(build), "--target", "_regrasp", "--parallel", str(os.cpu_count() or 1)],
                   check=True, stdout=sys.stderr)


def _metadata():
    return (f"Metadata-Version: 2.1\nName: regrasp\nVersion: {_version()}\n"
            "Summary: An exact oracle for grasps, regrasps and motions of a polygon held by four disc fingers\n"
            "Requires-Python: >=3.10\nProvides-Extra: strategies\nRequires-Dist: hypothesis; extra == 'strategies'\n")


def _wheel_file():
    return f"Wheel-Version: 1.0\nGenerator: regrasp wheel_backend\nRoot-Is-Purelib: false\nTag: {_tag()}\n"


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def _contents(build):
    # (name in the wheel, bytes): the module, the package's files, then the metadata.
    module = _module_in(build)
    package = SOURCE / "examples" / "python" / "regrasp"
    files = [(f"regrasp/{module.name}", module.read_bytes())]
    files += [(f"regrasp/{name}", (package / name).read_bytes()) for name in PYTHON_FILES]
    info = f"regrasp-{_version()}.dist-info"
    files += [(f"{info}/METADATA", _metadata().encode()), (f"{info}/WHEEL", _wheel_file().encode())]
    return info, files


def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    info = Path(metadata_directory) / f"regrasp-{_version()}.dist-info"
    info.mkdir(parents=True, exist_ok=True)
    (info / "METADATA").write_text(_metadata())
    (info / "WHEEL").write_text(_wheel_file())
    return info.name


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    given = (config_settings or {}).get("build-dir") or os.environ.get("REGRASP_BUILD_DIR")
    if given:
        return _write_wheel(Path(wheel_directory), Path(given).resolve())
    # A fresh build, removed once its module is in the wheel.
    with tempfile.TemporaryDirectory(prefix="regrasp-wheel-") as build:
        _fresh_build(Path(build))
        return _write_wheel(Path(wheel_directory), Path(build))


def _write_wheel(wheel_directory, build):
    info, files = _contents(build)
    name = f"regrasp-{_version()}-{_tag()}.whl"
    records = [_record_line(path, data) for path, data in files] + [f"{info}/RECORD,,"]
    with zipfile.ZipFile(wheel_directory / name, "w", zipfile.ZIP_DEFLATED) as wheel:
        for path, data in files:
            wheel.writestr(path, data)
        wheel.writestr(f"{info}/RECORD", "\n".join(records) + "\n")
    return name
