#!/usr/bin/env bash
# Rewrites the public conformance suite (tests/data/conformance/suite/) from the program's
# generator: seed 1, size 10. Run it only when the generator changes on purpose, after raising
# kConformanceSuiteVersion (lib/experiments/include/regrasp/experiments/conformance_kit.hpp),
# and commit the new files with that change, saying why.
#   scripts/update-conformance-suite.sh [--program build/release/examples/regrasp]
set -euo pipefail
cd "$(dirname "$0")/.."
program=build/release/examples/regrasp
if [ "${1:-}" = "--program" ]; then program=$2; shift 2; fi
[ -x "$program" ] || { echo "update-conformance-suite: no program at $program (build first)" >&2; exit 2; }
"$program" conformance generate --out tests/data/conformance/suite --seed 1 --size 10
