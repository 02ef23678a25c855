#!/usr/bin/env bash
# Rewrites the golden outputs (tests/golden/<name>/) from the program, for every case of
# tests/golden/cases.txt or only the named ones. Run it only when an output changes on purpose,
# and commit the new files with the change that caused them, saying why.
#   scripts/update-golden.sh [--program build/release/examples/regrasp] [case ...]
set -euo pipefail
cd "$(dirname "$0")/.."
program=build/release/examples/regrasp
if [ "${1:-}" = "--program" ]; then program=$2; shift 2; fi
[ -x "$program" ] || { echo "update-golden: no program at $program (build first)" >&2; exit 2; }
program=$(realpath "$program")
data=$(realpath tests/data)
wanted=" $* "
while read -r name compare args; do
  case "$name" in ''|'#'*) continue ;; esac
  [ $# -eq 0 ] || [[ "$wanted" == *" $name "* ]] || continue
  scratch=$(mktemp -d)
  mkdir "$scratch/out"
  expanded=${args//\{data\}/$data}
  expanded=${expanded//\{out\}/$scratch/out}
  status=0
  # shellcheck disable=SC2086  # the arguments are split on purpose
  (cd "$scratch" && "$program" $expanded > "$scratch/stdout" 2> "$scratch/stderr") || status=$?
  dir=tests/golden/$name
  rm -rf "$dir"
  mkdir -p "$dir/files"
  echo "$status" > "$dir/status"
  [ "$compare" = all ] && cp "$scratch/stdout" "$dir/stdout"
  cp -r "$scratch/out/." "$dir/files/"
  # The commit changes with every commit: written as COMMIT, as the golden test reads it.
  find "$dir" -type f ! -name status -exec sed -i -e 's/\("commit": *"\)[^"]*"/\1COMMIT"/g' \
    -e 's/(commit [^)]*)/(commit COMMIT)/g' {} +
  rm -rf "$scratch"
  echo "update-golden: $name (exit $status, $(find "$dir/files" -type f | wc -l) files)"
done < tests/golden/cases.txt
