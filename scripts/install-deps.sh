#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages footlab needs that are not installed yet.
# Idempotent: installs nothing when everything is present. Debian 12 (bookworm).
set -euo pipefail

PACKAGES=(
  cmake ninja-build ccache g++ make pkg-config
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libboost-dev libboost-filesystem-dev libboost-serialization-dev libsqlite3-dev
  coinor-libipopt-dev libompl-dev libfcl-dev libz3-dev libcadical-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libcairo2-dev libmuparser-dev
  libnanoflann-dev libgtest-dev libbenchmark-dev libxml2-dev
  libopenmpi-dev openmpi-bin
  libdart-dev
  chromium fonts-dejavu-core
  libtinygltf-dev libjs-three
  clang libclang-rt-14-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
