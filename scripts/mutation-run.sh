#!/usr/bin/env bash
# Mutation testing (docs/testing.md): applies each mutant of tests/mutants.txt in turn, rebuilds
# incrementally, and runs the whole suite (`ctest`, stopping at the first failure) against it —
# first the one test a mutant names as its likely killer, if it names one (the whole suite only if
# that test passes). A mutant the suite survives is a failure (exit 1). Prints a table of mutants
# and the test that killed each.
#   scripts/mutation-run.sh [--ci] [--in-place BUILD_DIR] [ID ...]
# --ci: only the mutants marked `ci`, and the build is not rebuilt at the end (CI discards it).
# --in-place BUILD_DIR: mutate this working tree (it must be clean; every file is restored on exit) and rebuild BUILD_DIR, an existing build of it; without
# it a copy of the committed tree is configured and built in a scratch directory first.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
ci=0
build=""
wanted=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ci) ci=1; shift ;;
    --in-place) build=$(realpath "$2"); shift 2 ;;
    *) wanted+=("$1"); shift ;;
  esac
done
work=$(mktemp -d)
if [ -n "$build" ]; then
  tree=$root
  if [ -n "$(git -C "$tree" status --porcelain --untracked-files=no)" ]; then
    echo "mutation-run: the working tree has changes; commit or stash them first" >&2
    exit 2
  fi
else
  tree=$work/tree
  build=$work/build
  mkdir -p "$tree"
  git -C "$root" archive HEAD | tar -x -C "$tree"
  echo "mutation-run: building the unmutated tree in $build" >&2
  cmake -S "$tree" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DREGRASP_BUILD_BENCHMARKS=OFF > "$work/configure.log"
  cmake --build "$build" > "$work/build.log" 2>&1 || { tail -20 "$work/build.log" >&2; exit 2; }
fi
current=""
restore() {
  if [ -n "$current" ]; then cp "$work/original" "$tree/$current"; current=""; fi
}
trap 'restore; rm -rf "$work"' EXIT

status=0
left_out=browser
[ "$ci" -eq 0 ] || left_out="browser|python"
printf '| mutant | what it breaks | killed by |\n| --- | --- | --- |\n'
trim() { local v=$1; v=${v#"${v%%[! ]*}"}; printf '%s' "${v%"${v##*[! ]}"}"; }
while IFS='|' read -r id flag file expr what first; do
  id=$(trim "$id")
  case "$id" in ''|'#'*) continue ;; esac
  flag=$(trim "$flag"); file=$(trim "$file"); expr=$(trim "$expr"); what=$(trim "$what"); first=$(trim "$first")
  [ "$ci" -eq 0 ] || [ "$flag" = ci ] || continue
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " == *" $id "* ]]; then continue; fi
  cp "$tree/$file" "$work/original"
  current=$file
  sed -i "$expr" "$tree/$file"
  if cmp -s "$work/original" "$tree/$file"; then
    echo "mutation-run: mutant $id does not apply to $file" >&2
    exit 2
  fi
  if ! cmake --build "$build" > "$work/mutant.log" 2>&1; then
    killed="(does not build)"
  else
    # The browser test reads committed files only: no mutant can fail it. In CI the Python tests
    # are left out too (they compare the module with the program, both mutated; none kills a CI
    # mutant, and pip's installs cost each mutant's run some 10 s).
    killed=""
    if [ -n "$first" ]; then
      # The likely killer alone first: a mutant it kills costs one test, not the suite's run.
      if ! (cd "$build" && ctest --no-tests=error --timeout 600 -R "^${first}\$" > "$work/first.log" 2>&1); then
        if grep -q "No tests were found" "$work/first.log"; then
          echo "mutation-run: mutant $id names a test that does not exist: $first" >&2
          exit 2
        fi
        killed=$first
      fi
    fi
    if [ -z "$killed" ]; then
      (cd "$build" && ctest -j2 --stop-on-failure --timeout 600 -LE "$left_out" > "$work/ctest.log" 2>&1) || true
      # CTest's summary names the failed tests: "  12 - Travel.AHalfTurnTieGoesCounterClockwise (Failed)".
      killed=$(grep -E '^[[:space:]]*[0-9]+ - .* \(' "$work/ctest.log" | head -1 | sed -E 's/^[[:space:]]*[0-9]+ - //; s/ \(.*//' || true)
    fi
  fi
  if [ -z "$killed" ]; then
    killed="SURVIVED"
    status=1
  fi
  printf '| %s | %s | %s |\n' "$id" "$what" "$killed"
  restore
done < "$root/tests/mutants.txt"
# Leave the build matching the unmutated tree (CI's build is thrown away: not there).
if [ "$ci" -eq 0 ]; then
  cmake --build "$build" > "$work/final.log" 2>&1 || { echo "mutation-run: the restored tree does not build" >&2; exit 2; }
fi
exit $status
