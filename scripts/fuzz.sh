#!/usr/bin/env bash
# Builds the libFuzzer target for the scenario loader and the --set parser (fuzz/, clang 14,
# ASan + UBSan) in ./build-fuzz and runs it for a bounded time on a copy of fuzz/corpus (the
# repository is not modified). Exits non-zero on any crash, sanitizer report, leak, timeout
# (> 2 s for one input) or out-of-memory (> 1.5 GB resident, or one allocation > 100 MB), with no
# exception for any library's stack, and prints the reproducer.
#   usage: scripts/fuzz.sh [SECONDS]        (default 60)
#   reproduce a finding: build-fuzz/scenario_fuzzer FILE   (add the file to fuzz/corpus/ once fixed)
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache keys on paths relative to the checkout, so any clone (CI's included) reuses objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
DURATION_S=${1:-60}
[[ "$DURATION_S" =~ ^[0-9]+$ ]] || { echo "fuzz: SECONDS must be a whole number, got '$DURATION_S'" >&2; exit 2; }
scripts/setup.sh --no-build --with-clang

BUILD_DIR=build-fuzz
GENERATOR=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || GENERATOR=(-G Ninja)
cmake -S . -B "$BUILD_DIR" "${GENERATOR[@]}" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=Debug -DSLUNGSIM_FUZZ=ON -DBUILD_TESTING=OFF -DSLUNGSIM_BUILD_BENCH=OFF \
  >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" --target scenario_fuzzer

RUN_DIR=$(mktemp -d "$PWD/$BUILD_DIR/run.XXXXXX")
cp -r fuzz/corpus "$RUN_DIR/corpus"
mkdir "$RUN_DIR/findings"
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
SYMBOLIZER=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
[[ -n "$SYMBOLIZER" ]] && export ASAN_SYMBOLIZER_PATH="$SYMBOLIZER"

echo "fuzz: running $BUILD_DIR/scenario_fuzzer for ${DURATION_S} s in $RUN_DIR" >&2
rc=0
# SLUNGSIM_FUZZ_SEED fixes libFuzzer's mutation sequence (scripts/test.sh, so CI repeats the
# same exploration); unset, every run explores anew.
SEED_ARGS=()
[[ -n "${SLUNGSIM_FUZZ_SEED:-}" ]] && SEED_ARGS=(-seed="$SLUNGSIM_FUZZ_SEED")
# Limits of one input (the loader must reject anything within 1 s and 100 MB; the ASan build is
# a few times slower than a release build, and libFuzzer's RSS includes ASan's quarantine and
# the growing corpus: a peak of 458 MB in a 60 s run here):
# more than TIMEOUT_S wall seconds, more than RSS_LIMIT_MB of resident memory, or one allocation
# of more than MALLOC_LIMIT_MB is a finding, and every finding fails this stage, whatever the
# stack (yaml-cpp's included: no input reaches it that libfyaml did not accept).
TIMEOUT_S=2 RSS_LIMIT_MB=1536 MALLOC_LIMIT_MB=100
"$BUILD_DIR/scenario_fuzzer" "${SEED_ARGS[@]}" -max_total_time="$DURATION_S" -timeout="$TIMEOUT_S" \
  -rss_limit_mb="$RSS_LIMIT_MB" -malloc_limit_mb="$MALLOC_LIMIT_MB" -max_len=16384 \
  -dict=fuzz/scenario.dict -print_final_stats=1 -artifact_prefix="$RUN_DIR/findings/" \
  "$RUN_DIR/corpus" 2>&1 | tee "$RUN_DIR/fuzzer.log" >&2 || rc=${PIPESTATUS[0]}

shopt -s nullglob
findings=("$RUN_DIR"/findings/*)
if ((rc != 0 || ${#findings[@]})); then
  echo "fuzz: FAILED (exit $rc): ${#findings[@]} finding(s); the report above has the stack" >&2
  for f in "${findings[@]}"; do
    echo "---- reproducer $f (reproduce: $BUILD_DIR/scenario_fuzzer $f); first 40 lines:" >&2
    head -n 40 "$f" | cat -v >&2
    echo "----" >&2
  done
  exit 1
fi
rm -rf "$RUN_DIR"  # kept only when there is a finding to look at
echo "fuzz: OK, no finding in ${DURATION_S} s" >&2
