#!/usr/bin/env bash
# Whole-process time of `regrasp roadmap` (50 nodes, cluttered, one thread, all eight methods),
# the exact backend's continuous motions against the sampled backend at sd = 0.1, in paired
# runs on this machine; prints each pair and the median ratio exact / sampled per setting.
# A measurement, not a test (docs/speed.md).
#   scripts/roadmap-speed.sh [PROGRAM] [PAIRS]
set -euo pipefail
program=${1:-build/release/examples/regrasp}
pairs=${2:-5}
[ -x "$program" ] || { echo "roadmap-speed: no program at $program (build first)" >&2; exit 2; }
seconds() { local start end; start=$(date +%s.%N); "$@" > /dev/null; end=$(date +%s.%N); awk -v a="$start" -v b="$end" 'BEGIN {print b - a}'; }
for setting in "P2 75" "P1 25"; do
  set -- $setting
  ratios=()
  for ((k = 1; k <= pairs; ++k)); do
    args=(roadmap --polygon "$1" --radius-factor "$2" --environment cluttered --nodes 50 --threads 1 --sd 0.1)
    s=$(seconds "$program" "${args[@]}" --backend sampled)
    e=$(seconds "$program" "${args[@]}" --backend exact)
    r=$(awk -v e="$e" -v s="$s" 'BEGIN {print e / s}')
    ratios+=("$r")
    printf '%s d/%s pair %d: sampled %.2f s, exact %.2f s, ratio %.2f\n' "$1" "$2" "$k" "$s" "$e" "$r"
  done
  median=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
  printf '%s d/%s: median exact / sampled %.2f over %d pairs\n' "$1" "$2" "$median" "$pairs"
done
