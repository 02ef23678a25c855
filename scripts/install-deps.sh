#!/usr/bin/env bash
# Installs the Debian 12 packages regrasp builds with. Idempotent: packages already present are
# left alone, and apt is only asked when something is missing.
set -euo pipefail
packages=(cmake ninja-build g++ libgmp-dev libmpfr-dev libmpfi-dev libcgal-dev libboost-dev
          libboost-program-options-dev librapidcheck-dev libgtest-dev libbenchmark-dev
          nlohmann-json3-dev libflint-arb-dev clang libclang-rt-14-dev clang-format
          python3-dev python3-pybind11 pybind11-dev python3-pytest python3-hypothesis python3-jsonschema
          python3-numpy python3-pip python3-mypy python3-scipy chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
