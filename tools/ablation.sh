#!/usr/bin/env bash
# The robot interface ablation (README, "Robot interface profiles"): Cases III, IV and V, five
# repetitions each (REPS: ten move its means by 1.4 %, the median, far less than its variants
# differ; README), under the ideal robot, each effect of scenarios/profiles/realistic.yaml
# alone, all of them, the paper's own variants, and the elastic joints' assumed stiffness and damping
# swept. Writes RESULTS_DIR/<variant>/ (a batch each) and RESULTS_DIR/ablation.md (the table).
# The table's figures need no push-free run, so the runs skip it (--no-push-free: a quarter
# less to simulate; their summaries leave out the displacements and response times, but for
# the ideal runs taken from IDEAL_FROM, below, which keep theirs).
# IDEAL_FROM: a batch's results folder (tools/paper.sh gives its six cases') whose runs of cases
# III-V the ideal variant takes where they are its runs (`testbed batch --reuse`: the same resolved
# scenario and repetition), instead of running them again.
#   tools/ablation.sh [RESULTS_DIR] [REPS] [IDEAL_FROM]     (default: results/ablation, 5, none)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-results/ablation}"
reps="${2:-5}"
ideal_from="${3:-}"
testbed="${TESTBED:-build/testbed}"  # (a test gives its own build's)
[ -x "$testbed" ] || tools/setup.sh
if [ -n "$ideal_from" ] && [ ! -d "$ideal_from" ]; then
  echo "tools/ablation.sh: IDEAL_FROM '$ideal_from': no such folder (a batch's results):" \
    "nothing run, nothing replaced" >&2
  exit 2
fi
real=scenarios/profiles/realistic.yaml
paper=scenarios/profiles/paper_variants.yaml
# name | --profile (or -) | extra --set options
variants=(
  "ideal|-|"
  "latency|$real:latency|"
  "servo (own-model feedforward)|$real:servo|"
  "servo + model mismatch|$real:servo,mismatch|"
  "elastic joints|$real:elasticity|"
  "elastic, K = 3e3|$real:elasticity|--set interface.joint_stiffness_nm_rad=3000"
  "elastic, K = 3e4|$real:elasticity|--set interface.joint_stiffness_nm_rad=30000"
  "elastic, no damping|$real:elasticity|--set interface.joint_damping_nm_s_rad=0"
  "torque offsets|$real:sensors|"
  "torque offsets x10 (the accuracy bound)|$real:sensors|--set simulation.noise.tau_offset_nm=[6.4,-6.4,3.5,-3.5,2.2,-0.8,0.8]"
  "realistic (all)|$real|"
  "realistic, speed margin 0.90|$real|--set controller.velocity_limit_fraction=0.9"
  "paper: no CLIK|$paper:no_clik|"
  "paper: constant DLS damping|$paper:constant_dls|"
  "paper: 4 ms period|$paper:period_4ms|"
)
# a variant's batch, with the options after the scenarios
batch() {
  "$testbed" batch scenarios/case_3.yaml scenarios/case_4.yaml scenarios/case_5.yaml \
    --reps "$reps" --jobs "$(nproc)" --no-timeseries --no-push-free "$@" >/dev/null
}
options() {  # the variant $1's --profile and --set options, into opts
  IFS='|' read -r name profile extra <<<"$1"
  opts=()
  [ "$profile" != "-" ] && opts+=(--profile "$profile")
  # shellcheck disable=SC2206
  [ -n "$extra" ] && opts+=($extra)
  return 0
}
# every variant's options are checked (their job lists written, nothing run) before any result is
# replaced: a refused one stops the ablation with the batch's message, the last one left as it was
check=$(mktemp -d)
trap 'rm -rf "$check"' EXIT
for i in "${!variants[@]}"; do
  options "${variants[$i]}"
  if ! batch --out "$check/$i" --emit-jobs "$check/$i.jobs" "${opts[@]}" 2>"$check/err"; then
    cat "$check/err" >&2
    echo "tools/ablation.sh: variant '$name' refused (above): nothing run, nothing replaced" >&2
    exit 2
  fi
done
mkdir -p "$out"
index="$out/variants.txt"
: >"$index"
for v in "${variants[@]}"; do
  options "$v"
  dir="$out/$(echo "$name" | tr -c 'A-Za-z0-9\n' '_')"
  rm -rf "$dir"
  echo "== $name"
  # a batch whose runs stopped (exit 3) is the table's figure ("-"); any other failure is not
  [ "$name" = ideal ] && [ -n "$ideal_from" ] && opts+=(--reuse "$ideal_from")
  rc=0
  batch --out "$dir" "${opts[@]}" || rc=$?
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then
    echo "tools/ablation.sh: variant '$name': the batch failed (exit $rc): no table written" >&2
    exit "$rc"
  fi
  printf '%s|%s\n' "$name" "$dir" >>"$index"
done
python3 tools/ablation_table.py "$index" >"$out/ablation.md"
cat "$out/ablation.md"
