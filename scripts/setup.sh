#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for slungsim and builds it (Release) in ./build.
# Idempotent: installs only missing Debian packages, then configures and builds.
#   usage: scripts/setup.sh            (run as root, or with sudo available)
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache clang-format
  libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtbb-dev
  libgtest-dev libbenchmark-dev
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libpng-dev libfreetype-dev fonts-dejavu-core
  gnuplot-nox
  slurm-wlm munge parallel
)

cd "$(dirname "$0")/.."

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install packages" >&2; exit 1; }
    SUDO="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_DIR=${SLUNGSIM_BUILD_DIR:-build}
GENERATOR=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || GENERATOR=(-G Ninja)
cmake -S . -B "$BUILD_DIR" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
