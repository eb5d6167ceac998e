#!/usr/bin/env bash
# The main job: the paper's six cases, ten repetitions each, with statistics, frames and a video of
# the first repetition of each case, the isolated pushes (Voigt against Maxwell, at two and three levels, and
# under the wag a sweep over the laws' Kd), the robot interface ablation, figures and the report.
#   tools/paper.sh [RESULTS_DIR [RENDERS_DIR]]      (default: results/ and renders/)
# The job owns its folder: it replaces what an earlier main job (of any version) left there
# (--force), and always writes the same repetitions, so nothing stale is mixed in.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out="${1:-results}"
renders="${2:-renders}"
status=0
cases=0
build/testbed batch scenarios/case_*.yaml --reps 10 --jobs "$(nproc)" --out "$out" --force \
  --render --render-dir "$renders" --mp4 || cases=$?
status=$cases
build/testbed batch scenarios/isolated/*.yaml --reps 1 --jobs "$(nproc)" --out "$out/isolated" --force \
  || status=$?
build/testbed batch scenarios/isolated/voigt_wag.yaml scenarios/isolated/maxwell_wag.yaml \
  --reps 10 --jobs "$(nproc)" --out "$out/isolated_kd" --no-timeseries --force \
  --sweep tasks.2.Kd=100,200,400,800,1800,3600 || status=$?
build/testbed batch scenarios/human/*.yaml --reps 1 --jobs "$(nproc)" --out "$out/human" --force \
  || status=$?
# (the board's figures are the circle's, the observer's, the laws' and the contact's: none is
# against a push-free twin, so its runs skip it, as the ablation's do)
build/testbed batch scenarios/case_*.yaml --reps 10 --jobs "$(nproc)" --out "$out/board" --force \
  --no-timeseries --no-push-free --set board.contact=true || status=$?
# (the ablation's ideal runs are the six cases' own, where their batch ran them: not where it
# was refused (exit 2) and its folder still holds an earlier job's)
ideal=()
if [ "$cases" -eq 0 ] || [ "$cases" -eq 3 ]; then ideal=("$out"); fi
tools/ablation.sh "$out/ablation" 5 "${ideal[@]}" >/dev/null || status=$?
build/testbed report "$out" --render-dir "$renders"
exit "$status"
