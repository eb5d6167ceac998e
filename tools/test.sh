#!/usr/bin/env bash
# Builds the testbed and runs every test (unit, integration, regression) through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
