#!/usr/bin/env bash
# Installs every Debian package dembench needs (Debian 12, as root). Safe to
# run again: when everything is present it touches nothing; otherwise it runs
# apt-get update first, then installs what is missing.
set -euo pipefail

PACKAGES=(
  # toolchain
  g++ cmake ninja-build pkg-config git
  # sanitizers and fuzzers (scripts/sanitize.sh, scripts/fuzz.sh): clang++,
  # libFuzzer and the sanitizer runtimes, LLVM's OpenMP with the Archer tool
  clang libclang-rt-14-dev libomp-14-dev
  # libraries
  libeigen3-dev libhdf5-dev hdf5-tools libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev libssl-dev
  # the engines under test, and what their drivers and the report use
  yade liggghts lammps openmpi-bin
  python3 python3-h5py python3-numpy python3-matplotlib
  # headless browser for the report's rendering test
  chromium
  # ParaView (liggghts recommends it) and an X server for pvbatch, which
  # Debian builds for X only: the paraview.opens_trajectory test
  paraview xvfb
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} Debian packages are installed."
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root to install them." >&2
  exit 1
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q "${missing[@]}"
echo "setup: done."
