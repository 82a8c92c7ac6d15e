#!/usr/bin/env bash
# The whole test (README command (b), what .ci/run runs): installs the packages (scripts/setup.sh,
# clang included), builds every target in ./build, runs the test suite, then the sanitizer run
# (scripts/sanitize.sh, ./build-asan) and 60 s of fuzzing (scripts/fuzz.sh, ./build-fuzz).
# Every stage runs even if an earlier one failed; exits non-zero if any failed, and ends with
# one line per stage (ctest's "N% tests passed" lines and the names of failed tests included).
#   usage: scripts/test.sh [FUZZ_SECONDS]      (default 60)
set -uo pipefail
cd "$(dirname "$0")/.."
FUZZ_S=${1:-60}
LOG_DIR=$(mktemp -d "${TMPDIR:-/tmp}/slungsim-test.XXXXXX")
summary=()
failed=0

stage() {  # stage NAME COMMAND...: runs it, output to the terminal and to LOG_DIR/NAME.log
  local name=$1 start rc
  shift
  echo "==== test: $name: $*" >&2
  start=$(date +%s)
  "$@" 2>&1 | tee "$LOG_DIR/$name.log"
  rc=${PIPESTATUS[0]}
  local line="$name: $([[ $rc == 0 ]] && echo ok || echo "FAILED (exit $rc)"), $(($(date +%s) - start)) s"
  local tally
  tally=$(grep -E '^[0-9]+% tests passed' "$LOG_DIR/$name.log" | tail -n 1)
  [[ -n "$tally" ]] && line+=" | $tally"
  summary+=("$line")
  # the names of failed tests, so that the last lines of a CI log say which test to look at
  local failed_test
  while IFS= read -r failed_test; do
    summary+=("  failed: ${failed_test#"${failed_test%%[![:space:]]*}"}")
  done < <(sed -n '/^The following tests FAILED:/,/^Errors while running CTest/{/^[[:space:]]*[0-9]\+ - /p}' \
    "$LOG_DIR/$name.log")
  ((rc == 0)) || failed=1
  return "$rc"
}

stage setup scripts/setup.sh --all --with-clang || { printf '%s\n' "${summary[@]}" >&2; exit 1; }
stage tests ctest --test-dir build --output-on-failure -j2
stage sanitize scripts/sanitize.sh
stage fuzz env SLUNGSIM_FUZZ_SEED="${SLUNGSIM_FUZZ_SEED:-20261216}" scripts/fuzz.sh "$FUZZ_S"

echo "==== test: summary (logs in $LOG_DIR)"
printf '%s\n' "${summary[@]}"
if ((failed)); then
  echo "test: FAILED"
  exit 1
fi
echo "test: all stages passed"
