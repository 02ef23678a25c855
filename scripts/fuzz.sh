#!/usr/bin/env bash
# Fuzzes the program's inputs with clang's libFuzzer under ASan and UBSan (docs/testing.md,
# "Fuzzing"): builds the `fuzz` preset, then runs each target for SECONDS (default 60), one
# after the other, starting from its committed corpus in tests/fuzz/corpus/. New inputs and
# any crash reproducer go to a scratch directory (printed), never into the source tree.
#   scripts/fuzz.sh [SECONDS] [TARGET ...]   targets: check_line environment_file polygon_file study_file collision_study_file saved_roadmap conformance_answers
# Exit 0 when no target found anything; 1 with the reproducer's path otherwise. A reproducer is
# re-run without clang by build/<preset>/tests/fuzz/<target>_corpus FILE; commit it to the
# corpus with the fix.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(check_line environment_file polygon_file study_file collision_study_file saved_roadmap conformance_answers
                                     conformance_suite python_call)
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
work=$(mktemp -d)
echo "fuzz: $seconds s per target; new inputs and reproducers in $work"
status=0
for t in "${targets[@]}"; do
  mkdir -p "$work/$t"
  # -timeout: an input taking 30 s is a finding too; -rss_limit_mb: so is a 2 GB allocation.
  if build/fuzz/tests/fuzz/${t}_fuzz -max_total_time="$seconds" -max_len=4096 -timeout=30 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$work/$t-" "$work/$t" "tests/fuzz/corpus/$t" > "$work/$t.log" 2>&1; then
    echo "fuzz: $t: $(grep -E '^stat::number_of_executed_units' "$work/$t.log" | awk '{print $2}') runs, nothing found"
  else
    status=1
    echo "fuzz: $t FOUND something; log $work/$t.log, reproducer:" $(ls "$work/$t-"* 2>/dev/null)
    tail -40 "$work/$t.log"
  fi
done
exit $status
