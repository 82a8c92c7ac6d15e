#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for slungsim and builds the CLI and the Python module
# (Release) in ./build.
# Idempotent: installs only missing Debian packages and, when report/web/package-lock.json
# changed, the report page's pinned JavaScript libraries (npm ci), then configures and builds.
#   usage: scripts/setup.sh [--all] [--with-clang] [--no-build]   (as root, or with sudo)
#     (default)     build the CLI, build/slungsim (what `slungsim run` needs), and the Python module,
#                   build/python/slungsim (PYTHONPATH=build/python python3 -c "import slungsim")
#     --all         build every target (tests and benchmarks too), as scripts/test.sh does, and
#                   install pandas and matplotlib (the Python tests and examples use them) and
#                   MuJoCo (bench/mujoco_peer_bench)
#     --with-clang  also install clang 14, its sanitizer/fuzzer runtimes and llvm-symbolizer
#                   (scripts/sanitize.sh, scripts/fuzz.sh)
#     --no-build    install packages only
# The one place that installs packages: scripts/sanitize.sh and scripts/fuzz.sh call it too.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache clang-format
  libbullet-dev libeigen3-dev libyaml-cpp-dev libfyaml-dev libcli11-dev nlohmann-json3-dev libtbb-dev
  libgtest-dev libbenchmark-dev
  nettle-dev  # SHA-256 of each run's scenario.yaml (worlds/Sha256.hpp)
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  ffmpeg  # bench/render_bench's baseline: ffmpeg's own libx264 encode of its testsrc2 source
  # surfaceless EGL: libEGL + headers (GLVND), Mesa's EGL vendor with EGL_PLATFORM_SURFACELESS_MESA
  # (libEGL_mesa.so.0), and the llvmpipe driver it loads at run time (swrast_dri.so)
  libegl-dev libegl-mesa0 libgl1-mesa-dri
  libpng-dev libfreetype-dev fonts-dejavu-core
  gnuplot-nox time
  slurm-wlm munge parallel
  python3 python3-dev pybind11-dev python3-numpy python3-pytest
  # `slungsim report`: chromium runs its page headless in the tests (tests/report/)
  chromium
)
# npm installs the report page's pinned JavaScript libraries (report/web). Debian's nodejs and
# npm unless a node with its own npm is there already (NodeSource's nodejs bundles npm and
# conflicts with Debian's npm package).
command -v npm >/dev/null || PACKAGES+=(nodejs npm)
# What the Python tests and examples use when present (telemetry_frame, the plot example).
PYTHON_EXTRAS=(python3-pandas python3-matplotlib)
# MuJoCo 2.2.2, the benchmark-only peer of bench/mujoco_peer_bench (nothing else links it).
BENCH_PACKAGES=(libmujoco-dev)
# clang++-14, the ASan/UBSan/libFuzzer runtimes, llvm-symbolizer-14 (readable sanitizer stacks).
CLANG_PACKAGES=(clang-14 libclang-rt-14-dev llvm-14)

TARGETS=(--target slungsim slungsim-python)
BUILD=1
for arg in "$@"; do
  case "$arg" in
    --all) TARGETS=(); PACKAGES+=("${PYTHON_EXTRAS[@]}" "${BENCH_PACKAGES[@]}") ;;
    --with-clang) PACKAGES+=("${CLANG_PACKAGES[@]}") ;;
    --no-build) BUILD=0 ;;
    *) echo "setup: unknown option '$arg' (see the usage at the top of $0)" >&2; exit 2 ;;
  esac
done

cd "$(dirname "$0")/.."
# ccache keys on paths relative to the checkout, so any clone (CI's included) reuses objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1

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

# The report page's JavaScript libraries (uPlot, three.js) at the versions report/web's
# package-lock.json pins, from the npm registry; skipped when that lock file is what was
# installed last (the stamp holds its SHA-256).
WEB=report/web
LOCK_SUM=$(sha256sum "$WEB/package-lock.json" | cut -d' ' -f1)
if [[ "$(cat "$WEB/node_modules/.slungsim-lock-sha256" 2>/dev/null)" != "$LOCK_SUM" ]]; then
  echo "setup: npm ci in $WEB" >&2
  (cd "$WEB" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$LOCK_SUM" >"$WEB/node_modules/.slungsim-lock-sha256"
fi

((BUILD)) || exit 0
BUILD_DIR=${SLUNGSIM_BUILD_DIR:-build}
GENERATOR=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || GENERATOR=(-G Ninja)
cmake -S . -B "$BUILD_DIR" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" "${TARGETS[@]}"
