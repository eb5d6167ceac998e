#!/usr/bin/env bash
# The main job: the paper's six cases, ten repetitions each, with statistics, frames of the first
# repetition of each case, the isolated-push pair (Voigt against Maxwell), figures and the report.
#   tools/paper.sh [RESULTS_DIR [RENDERS_DIR]]      (default: results/ and renders/)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out="${1:-results}"
renders="${2:-renders}"
status=0
build/testbed batch scenarios/case_*.yaml --reps 10 --jobs "$(nproc)" --out "$out" \
  --render --render-dir "$renders" || status=$?
build/testbed batch scenarios/isolated/voigt.yaml scenarios/isolated/maxwell.yaml --reps 1 \
  --jobs "$(nproc)" --out "$out/isolated" || status=$?
build/testbed report "$out" --render-dir "$renders"
exit "$status"
