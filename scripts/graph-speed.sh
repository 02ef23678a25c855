#!/usr/bin/env bash
# Whole-process CPU time of `regrasp graph --grasps 100 --threads 1`, the exact backend against the
# sampled one at o = 0.95, on P1-P4 at r = d/25 and d/75, in paired runs on this machine (the two
# backends alternate, so that a change in the machine's speed meets both); prints each pair and
# the median ratio exact / sampled per setting. A measurement, not a test (docs/speed.md).
#   scripts/graph-speed.sh [PROGRAM] [PAIRS]
set -euo pipefail
program=${1:-build/release/examples/regrasp}
pairs=${2:-5}
[ -x "$program" ] || { echo "graph-speed: no program at $program (build first)" >&2; exit 2; }
# CPU seconds (user + system) of one run: steadier than wall time on a shared machine.
seconds() { local TIMEFORMAT='%U %S' t; t=$( { time "$@" > /dev/null; } 2>&1 ); awk -v t="$t" 'BEGIN {split(t, a, " "); print a[1] + a[2]}'; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
echo "graph-speed: $(date -u +%Y-%m-%d), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
for polygon in P1 P2 P3 P4; do
  for factor in 25 75; do
    ratios=()
    for ((k = 1; k <= pairs; ++k)); do
      args=(graph --polygon "$polygon" --radius-factor "$factor" --grasps 100 --threads 1)
      s=$(seconds "$program" "${args[@]}" --backend sampled --overlap 0.95)
      e=$(seconds "$program" "${args[@]}" --backend exact)
      ratios+=("$(awk -v e="$e" -v s="$s" 'BEGIN {print e / s}')")
      [ -t 1 ] && printf '  %s d/%s pair %d: sampled %.3f s, exact %.3f s\n' "$polygon" "$factor" "$k" "$s" "$e"
    done
    printf '%s d/%s: median exact / sampled %.2f over %d pairs\n' "$polygon" "$factor" \
      "$(printf '%s\n' "${ratios[@]}" | median)" "$pairs"
  done
done
