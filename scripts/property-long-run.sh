#!/usr/bin/env bash
# The long run of the property tests: at least 10^6 cases across the properties, two
# at a time, each with its own budget. Usage: scripts/property-long-run.sh [BUILD_DIR] [SEED]
# Prints one line per property: cases, seconds, result, and the tags RapidCheck counted.
set -euo pipefail
build=${1:-build/release}
seed=${2:-1}
binary="$build/tests/regrasp_property_tests"
[ -x "$binary" ] || { echo "no $binary: build first (cmake --build --preset release)" >&2; exit 2; }
out=$(mktemp -d)
# Run a copy, so that rebuilding meanwhile does not change the binary under the run.
cp "$binary" "$out/regrasp_property_tests"
binary="$out/regrasp_property_tests"
# property:cases (cheaper properties get more cases; about 40 CPU-minutes in all)
plan="StaticVerdictsAgreeOutsideTheDegeneracyBand:160000
ExactValidImpliesSampledValidAtEveryOverlap:150000
ExactAnswersRecheckIndependently:100000
RegraspsEndingAtTwoRadiiAreDecided:60000
RegraspsGrazingABoundaryMidMotionAreDecided:60000
SamplingFindsEveryFailureLongerThanItsStep:100000
SampledWitnessesAreTheSamplesOfTheStepRule:100000
GraspGraphsEqualAnIndependentRecount:20000
ExactVerdictsAreInvariantUnderExactSimilarities:120000
ReversedRegraspsHaveTheSameExactVerdict:150000
ExactVerdictsAreInvariantUnderRelabellingTheFingers:100000
ExactContactVerdictsAreInvariantUnderStartingTheVertexListElsewhere:100000
ExactVerdictsAreInvariantUnderStartingTheVertexListElsewhere:100000
BothDescriptionsOfAJunctionGiveOneVerdict:100000
GraspsSolvedOntoTheFormClosureBoundaryAreNotFormClosure:100000
RegraspsBetweenExactContactsRecheckExactly:100000
SequentialRegraspsAcrossVerticesAreDecidedAndRecheck:50000
ParallelRegraspsAcrossVerticesWhileOthersMoveAreDecidedAndRecheck:50000
FingersSentPastEachOtherAreInvalid:100000
JsonRoundTripsExactly:100000
TravelGoesTheWayTheModelSays:100000
CollisionVerdictsAgreeAwayFromTouching:100000
TurnsInPlaceSweptAgreeWithTheAdvancement:100000"
echo "$plan" | xargs -P 2 -I{} bash -c '
  name=${1%%:*}; cases=${1##*:}
  start=$(date +%s)
  if RC_PARAMS="seed='"$seed"' max_success=$cases" "'"$binary"'" --gtest_filter="BackendProperties.$name" > "'"$out"'/$name.log" 2>&1
  then result=passed; else result=FAILED; fi
  echo "$name $cases cases $(( $(date +%s) - start )) s $result" > "'"$out"'/$name.summary"
' _ {}
total=0
while IFS=: read -r name cases; do
  cat "$out/$name.summary"
  grep -E '^ *[0-9.]+% - ' "$out/$name.log" | grep -i 'band\|degenerate' | sed 's/^/    /' || true
  total=$((total + cases))
done <<< "$plan"
echo "total $total cases; logs in $out"
grep -l FAILED "$out"/*.summary > /dev/null && exit 1 || exit 0
