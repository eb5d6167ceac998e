#!/usr/bin/env bash
# Configures and builds one build tree of this checkout, quietly, on every core:
#   tools/build.sh DIR [CMAKE_OPTIONS...]
# Used by tools/setup.sh, tools/bench.sh, tools/mutants.sh and .ci/run. A new tree is made with
# Ninja where it is installed: it compiles a target's sources while the libraries the target links
# are still being built, where Make waits for them (a build from scratch about 10 % sooner on two
# cores). It is compiled with clang++ where installed, unless CXX or CMAKE_CXX_COMPILER names a
# compiler: Debian's clang 14 compiles the testbed in about half of g++ 12's time, the sanitizer
# build too (the figures are the same to the bit; the tests compare them). A tree keeps the
# generator and the compiler it was made with.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
dir=$1
shift
new_tree=()
if [ ! -f "$dir/CMakeCache.txt" ]; then
  if command -v ninja >/dev/null; then new_tree+=(-G Ninja); fi
  if [ -z "${CXX:-}" ] && [[ " $* " != *" -DCMAKE_CXX_COMPILER="* ]] && command -v clang++ >/dev/null; then
    new_tree+=(-DCMAKE_CXX_COMPILER=clang++)
  fi
fi
cmake -S "$source_dir" -B "$dir" "${new_tree[@]}" "$@" >/dev/null
if grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$dir/CMakeCache.txt"; then
  cmake --build "$dir" -j"$(nproc)" -- --quiet
else
  cmake --build "$dir" -j"$(nproc)" -- --no-print-directory --quiet
fi
