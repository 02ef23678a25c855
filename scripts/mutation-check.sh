#!/usr/bin/env bash
# Do the property tests bite? Applies each mutation below to a fresh copy of the
# committed tree, builds the property tests there, runs them with a fixed seed, and reports
# which properties caught the mutation. A mutation no property catches is a failure of this
# script (exit 1). Usage: scripts/mutation-check.sh [CASES] [SEED]   (about 3 minutes each)
set -euo pipefail
cases=${1:-500}
seed=${2:-20261214}
root=$(git rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name | file | sed expression (must change the file)
mutations=(
  "count an unsettled sign as certified (exact: a cofactor the filter left undecided counts as having the stage's sign)|exact/src/exact_checker.cpp|s/if (static_cast<int>(fs.sign\[k\]) == sign) open \&= ~(1u << k);/if (static_cast<int>(fs.sign[k]) != -sign) open \&= ~(1u << k);/"
  "drop the distance check (sampled grasps)|sampled/src/sampled_checker.cpp|s/const int pair = overlapping_pair({fingers\[0\].centre, fingers\[1\].centre, fingers\[2\].centre, fingers\[3\].centre}, radius);/const int pair = -1;/"
  "sample one step fewer (N - 1 intervals)|sampled/src/sampled_checker.cpp|s/return n < 1 ? 1 : static_cast<std::int64_t>(n);/return n < 2 ? 1 : static_cast<std::int64_t>(n) - 1;/"
  "wrap the travel the wrong way (shortest goes the long way)|lib/src/model/finger_travel.cpp|s/    if (d > half)/    if (d > 0)/"
)

status=0
printf '| mutation | caught by |\n| --- | --- |\n'
for m in "${mutations[@]}"; do
  IFS='|' read -r name file expr <<< "$m"
  copy="$work/copy"
  rm -rf "$copy" && mkdir -p "$copy"
  git -C "$root" archive HEAD | tar -x -C "$copy"
  sed -i "$expr" "$copy/$file"
  if git -C "$root" show "HEAD:$file" | cmp -s - "$copy/$file"; then
    echo "mutation \"$name\" did not apply to $file" >&2
    exit 2
  fi
  cmake -S "$copy" -B "$copy/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DREGRASP_BUILD_BENCHMARKS=OFF > "$work/configure.log"
  cmake --build "$copy/build" --target regrasp_property_tests > "$work/build.log" 2>&1 || {
    echo "mutation \"$name\" does not build:" >&2; tail -20 "$work/build.log" >&2; exit 2; }
  RC_PARAMS="seed=$seed max_success=$cases" "$copy/build/tests/regrasp_property_tests" > "$work/run.log" 2>&1 || true
  caught=$(grep -oE '^\[  FAILED  \] BackendProperties\.[A-Za-z0-9]+' "$work/run.log" | sed 's/.*BackendProperties\.//' | sort -u | paste -sd, - || true)
  if [ -z "$caught" ]; then
    caught="NOTHING"
    status=1
  fi
  printf '| %s | %s |\n' "$name" "$caught"
done
exit $status
