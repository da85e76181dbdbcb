#!/usr/bin/env bash
# Installs what pedgait needs on Debian 12, as root: compilers and CMake, the libraries (yaml-cpp,
# CLI11, nlohmann-json, ODE, cpp-httplib), GoogleTest and Google Benchmark, gnuplot for the
# figures, clang-14 with libFuzzer for the fuzz targets, pybind11, NumPy, pytest, matplotlib and
# Dask for the Python module and its examples, check_urdf (liburdfdom-tools) and PyYAML for the
# URDF tests, Chromium for the viewer's browser tests, Node.js
# and npm when they are missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libode-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  clang-14 libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-dask
  python3-distributed python3-yaml liburdfdom-tools
)
[[ "${PEDGAIT_NO_BROWSER:-0}" == 1 ]] || packages+=(chromium)
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -eq 0 ]] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
