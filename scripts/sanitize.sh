#!/usr/bin/env bash
# Builds the test suite with clang 14, AddressSanitizer + UndefinedBehaviorSanitizer (incl.
# float-cast-overflow, which GCC 12's UBSan lacks), every finding fatal, in ./build-asan, and
# runs ctest there. Builds only what the tests need (no benchmarks); objects are reused through
# ccache. The Python module is not built here (an ASan extension cannot load into Debian's
# python3); its pytest suite runs in the plain build. Exits non-zero on any failed test or
# sanitizer report.
#   usage: scripts/sanitize.sh [extra ctest arguments, e.g. -R Loader]
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache keys on paths relative to the checkout, so any clone (CI's included) reuses objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
ROOT=$PWD
scripts/setup.sh --no-build --with-clang

BUILD_DIR=${SLUNGSIM_ASAN_BUILD_DIR:-build-asan}
SAN="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
GENERATOR=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || GENERATOR=(-G Ninja)
cmake -S . -B "$BUILD_DIR" "${GENERATOR[@]}" \
  -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=Asan \
  -DCMAKE_CXX_FLAGS_ASAN="-O1 -g -fno-omit-frame-pointer $SAN" \
  -DCMAKE_EXE_LINKER_FLAGS_ASAN="$SAN" \
  -DSLUNGSIM_BUILD_BENCH=OFF -DSLUNGSIM_FUZZ=OFF -DSLUNGSIM_PYTHON=OFF -DBUILD_TESTING=ON >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"

# Child processes (the CLI tests run build-asan/slungsim) inherit these.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0"
SYMBOLIZER=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
[[ -n "$SYMBOLIZER" ]] && export ASAN_SYMBOLIZER_PATH="$SYMBOLIZER"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j2 "$@"
