#!/usr/bin/env bash
# Builds and runs the benchmarks (tests/benchmarks/), then prints the budgets of the README's
# "Performance" table from their figures. Writes build-bench/bench/{controller,render,batch}.json.
# Takes about 6 minutes; run it on a quiet machine. Arguments go to every benchmark binary.
set -euo pipefail
cd "$(dirname "$0")/.."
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
/usr/bin/python3 tools/bench_table.py build-bench/bench
