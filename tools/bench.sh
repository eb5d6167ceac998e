#!/usr/bin/env bash
# Builds and runs the benchmarks (tests/benchmarks/), then prints the budgets of the README's
# "Performance" table from their figures. Writes build-bench/bench/{controller,render,batch}.json.
# Takes about 6 minutes; run it on a quiet machine. Arguments go to every benchmark binary.
#   tools/bench.sh [--long] [BENCHMARK_ARGS...]
# --long also times, after the benchmarks, the main job (tools/paper.sh after its build) and CI
# (.ci/run, build included) each on a fresh clone in a temporary directory, with the compiler cache
# as this machine has it (about 20 minutes more): build-bench/bench/long.json.
set -euo pipefail
cd "$(dirname "$0")/.."
long=0
if [[ "${1:-}" == --long ]]; then
  long=1
  shift
fi
tools/setup.sh libbenchmark-dev liborocos-kdl-dev valgrind
tools/build.sh build-bench -DCMAKE_BUILD_TYPE=Release -DTESTBED_BUILD_TESTS=OFF \
  -DTESTBED_BUILD_BENCHMARKS=ON
mkdir -p build-bench/bench
for b in controller render batch; do
  echo "== ${b}_bench"
  build-bench/${b}_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out=build-bench/bench/$b.json --benchmark_out_format=json "$@"
done
# the step's instructions under callgrind: a count the host's speed does not move (Step alone)
echo "== the step's instructions (callgrind)"
valgrind --tool=callgrind --callgrind-out-file=build-bench/bench/step.callgrind --compress-strings=no \
  --dump-instr=no --collect-atstart=no --toggle-collect='controller::Controller::Step*' \
  build-bench/controller_bench --benchmark_filter='BM_ControllerStep_CaseVI$' --benchmark_min_time=0.2 \
  >/dev/null 2>&1
rm -f build-bench/bench/long.json
if ((long)); then
  # a command's seconds and exit status, and the compiler cache's hits and misses during it
  cache() { ccache --print-stats 2>/dev/null | awk '/^(direct|preprocessed)_cache_hit/ {h += $2}
    /^cache_miss/ {m = $2} END {print h + 0, m + 0}'; }
  timed() {
    local before after start status=0
    before=$(cache)
    start=$(date +%s%N)
    "$@" >/dev/null 2>&1 || status=$?
    after=$(cache)
    printf '%s %s %s %s' "$((($(date +%s%N) - start) / 1000000))e-3" "$status" "$before" "$after"
  }
  clones=$(mktemp -d)
  trap 'rm -rf "$clones"' EXIT
  echo "== tools/paper.sh on a fresh clone, after its build"
  git clone -q . "$clones/paper"
  (cd "$clones/paper" && tools/setup.sh >/dev/null)
  read -r paper paper_status _ <<<"$(cd "$clones/paper" && timed tools/paper.sh)"
  echo "== .ci/run on a fresh clone"
  git clone -q . "$clones/ci"
  read -r ci ci_status hits0 misses0 hits1 misses1 <<<"$(cd "$clones/ci" && timed env CI=true bash .ci/run)"
  printf '{"paper_s": %s, "paper_status": %d, "ci_s": %s, "ci_status": %d, "ci_cache_hits": %d, "ci_cache_misses": %d}\n' \
    "$paper" "$paper_status" "$ci" "$ci_status" $((hits1 - hits0)) $((misses1 - misses0)) \
    >build-bench/bench/long.json
fi
/usr/bin/python3 tools/bench_table.py build-bench/bench
