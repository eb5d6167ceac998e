#!/usr/bin/env bash
# The main job: the paper's six cases, ten repetitions each, with statistics, into results/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out="${1:-results}"
build/testbed batch scenarios/case_*.yaml --reps 10 --jobs "$(nproc)" --out "$out"
