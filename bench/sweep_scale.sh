#!/usr/bin/env bash
# Sweeps at cluster scale (README, "Performance"): wall time, peak RSS (GNU time's %M, the
# process's own high-water mark) and the number of files a sweep leaves, for a Monte Carlo
# experiment of N runs (one random draw per run) as one shard and as shard 0 of 100, dry run and
# real, kept as run folders (--output runs) and as rows (--output rows).
#   usage: bench/sweep_scale.sh [--bin build/slungsim] [--runs "10000 100000"] [--duration 0.01]
#            [--jobs 2] [--modes "runs rows"] [--shards "0/1 0/100"] [--real-max 100000]
# A binary without --output rows (main before it) is measured with --modes runs. Prints one
# table row per case: runs, shards, what, mode, wall [s], CPU (user + system) [s] (less
# sensitive than wall to other load on the machine), peak RSS [MB], files left. "shard 0" of
# 100 is one of the 100 processes a cluster runs (the others cost the same).
set -euo pipefail
bin=build/slungsim runs="10000 100000" duration=0.01 jobs=2 modes="runs rows" real_max=100000
shard_list="0/1 0/100"
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2 ;; --runs) runs=$2 ;; --duration) duration=$2 ;; --jobs) jobs=$2 ;;
    --modes) modes=$2 ;; --real-max) real_max=$2 ;; --shards) shard_list=$2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
command -v /usr/bin/time >/dev/null || { echo "needs GNU time (apt-get install time)" >&2; exit 2; }
scratch=$(mktemp -d "${TMPDIR:-/tmp}/sweep_scale.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

experiment() {  # $1 = run count
  cat >"$scratch/mc$1.yaml" <<YAML
name: mc$1
base: hover
set:
  duration_s: $duration
random:
  count: $1
  seed: 7
  keys:
    input_noise.thrust_variance_N2: {uniform: [0.001, 0.01]}
YAML
  echo "$scratch/mc$1.yaml"
}

# measure LABEL ARGS...: runs the CLI under GNU time; prints wall and peak RSS [MB]
measure() {
  /usr/bin/time -f "%e %U %S %M" -o "$scratch/time.txt" "$bin" "$@" >/dev/null 2>"$scratch/err.txt" ||
    { echo "failed: $bin $*" >&2; tail -3 "$scratch/err.txt" >&2; return 1; }
  awk '{printf "%8.2f %8.2f %8.1f", $1, $2 + $3, $4 / 1024}' "$scratch/time.txt"
}

printf "%8s %6s %-14s %-5s %8s %8s %8s %8s\n" runs shards what mode wall_s cpu_s rss_MB files
for n in $runs; do
  file=$(experiment "$n")
  for shard in $shard_list; do
    shards=${shard#*/}
    printf "%8s %6s %-14s %-5s %s %8s\n" "$n" "$shards" "dry run" - \
      "$(measure sweep "$file" --dry-run --shard "$shard")" -
    [ "$n" -le "$real_max" ] || continue
    for mode in $modes; do
      out="$scratch/out_${n}_${shards}_$mode"
      extra=()
      [ "$mode" = runs ] || extra=(--output "$mode")
      t=$(measure sweep "$file" --out "$out" --jobs "$jobs" --shard "$shard" "${extra[@]}")
      printf "%8s %6s %-14s %-5s %s %8s\n" "$n" "$shards" "shard 0 real" "$mode" "$t" \
        "$(find "$out" -type f | wc -l)"
      rm -rf "$out"
    done
  done
done
