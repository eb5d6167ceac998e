#!/usr/bin/env bash
# Configures and builds one build tree of this checkout, quietly, on every core:
#   tools/build.sh DIR [CMAKE_OPTIONS...]
# Used by tools/setup.sh, tools/bench.sh, tools/mutants.sh and .ci/run. A new tree is made with
# Ninja where it is installed: it compiles a target's sources while the libraries the target links
# are still being built, where Make waits for them (a build from scratch about 10 % sooner on two
# cores). A tree keeps the generator it was made with.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
dir=$1
shift
generator=()
if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S "$source_dir" -B "$dir" "${generator[@]}" "$@" >/dev/null
if grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$dir/CMakeCache.txt"; then
  cmake --build "$dir" -j"$(nproc)" -- --quiet
else
  cmake --build "$dir" -j"$(nproc)" -- --no-print-directory --quiet
fi
