#!/usr/bin/env bash
# Installs what pdamp needs on a fresh Debian 12 machine: the toolchain, the libraries it links
# (Eigen, arpack-ng, SuiteSparse/CHOLMOD on Debian's OpenBLAS, toml++, CLI11, nlohmann-json, fmt,
# GoogleTest, Google Benchmark), Open MPI for sweeps on MPI ranks, clang with libFuzzer for the
# fuzz preset, Gmsh for the mesh tests, matplotlib for the plots and SciPy for the statistics of
# the sensitivity analysis and the findings.
# Works as root or through sudo; does nothing when everything is already installed.
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config clang-format clang libclang-rt-dev
    libeigen3-dev libarpack2-dev libsuitesparse-dev libopenblas-dev
    libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    openmpi-bin libopenmpi-dev
    gmsh python3 python3-matplotlib python3-scipy
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all ${#packages[@]} packages present"
    exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
    as_root=()
elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
else
    echo "setup: need root or sudo to install: ${missing[*]}" >&2
    exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

# CHOLMOD's supernodal factorisation runs on whatever libblas.so.3 points at; make it OpenBLAS.
for alt in libblas.so.3 liblapack.so.3; do
    target=$(update-alternatives --list "$alt-x86_64-linux-gnu" 2>/dev/null | grep -m1 openblas || true)
    if [ -n "$target" ]; then
        "${as_root[@]}" update-alternatives --set "$alt-x86_64-linux-gnu" "$target" >/dev/null
    fi
done
