#!/usr/bin/env bash
# Installs, from Debian's packages, whatever tmbs needs that the machine lacks.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libfmt-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libboost-dev libtomlplusplus-dev nlohmann-json3-dev
  gnuplot-nox clang libclang-rt-14-dev clang-format clang-tidy tmux help2man gfortran
  pybind11-dev python3-dev python3-numpy python3-pytest python3-mypy
)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "tmbs: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "tmbs: these Debian packages are missing; run as root or install them: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
