#!/usr/bin/env bash
# The mutation check: applies each small change of tests/mutants/mutants.txt (a sign, a factor
# of two, a dropped term in the laws, the observer, the projector, the limits, the figures) alone
# to a copy of the tree, builds it and runs the test suite (CTest, unit tests first; not the
# regression gate of .ci/run, nor the check of the list itself, which every applied mutant fails).
# A mutant the suite does not fail has survived: the script lists every mutant with the first test
# that failed on it, and exits 1 if any survived.
#   tools/mutants.sh [LIST] [NAME_FILTER]     (copy and build in $MUTANTS_DIR, default /tmp/testbed-mutants)
#   tools/mutants.sh --check [LIST]           (only checks that each mutant's text is in its file once)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ "${1:-}" == --check ]]; then
  python3 - "${2:-tests/mutants/mutants.txt}" <<'PY'
import sys
stale = []
for number, line in enumerate(open(sys.argv[1]), 1):
    if not line.strip() or line.startswith("#"):
        continue
    parts = line.split("|")
    if len(parts) != 4:  # (a '|' in a mutant's text would split it)
        stale.append(f"{sys.argv[1]}:{number}: {len(parts)} fields, not 4 (file | text | change | what)")
        continue
    file, old = (part.strip() for part in parts[:2])
    count = open(file).read().count(old.replace("\\n", "\n"))
    if count != 1:
        stale.append(f"{sys.argv[1]}:{number}: the text of the mutant occurs {count} times in {file}")
print("\n".join(stale) or "every mutant's text is in its file once")
sys.exit(1 if stale else 0)
PY
  exit
fi
list=$(realpath "${1:-tests/mutants/mutants.txt}")
filter=${2:-}
work=${MUTANTS_DIR:-/tmp/testbed-mutants}
tools/setup.sh >/dev/null

# a copy of the tree as git sees it (tracked and new files), built once
rm -rf "$work/src" "$work/build"
mkdir -p "$work/src"
git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf - | tar -xf - -C "$work/src"
"$work/src/tools/build.sh" "$work/build" -DCMAKE_BUILD_TYPE=Release -DTESTBED_BUILD_TESTS=ON \
  >"$work/build.log" 2>&1

killed=0 survived=0 broken=0 n=0
report=""
while IFS= read -r line; do
  [[ -z "$line" || "$line" == \#* ]] && continue
  IFS='|' read -r file from to what <<<"$line"
  file=${file// /} what=${what#"${what%%[![:space:]]*}"}
  [[ -n "$filter" && "$what" != *"$filter"* ]] && continue
  n=$((n + 1))
  src="$work/src/$file"
  cp "$src" "$src.orig"
  # the change, literally (\n for a line break); it must match exactly once
  if ! python3 - "$src" "$from" "$to" <<'PY'
import sys
path, old, new = sys.argv[1], sys.argv[2].strip().replace("\\n", "\n"), sys.argv[3].strip().replace("\\n", "\n")
text = open(path).read()
if text.count(old) != 1:
    sys.exit(f"{path}: the text of the mutant occurs {text.count(old)} times")
open(path, "w").write(text.replace(old, new))
PY
  then
    result="NOT APPLIED (its text is not in $file once)"
    broken=$((broken + 1))
  elif ! cmake --build "$work/build" -j"$(nproc)" -- --quiet >"$work/build.log" 2>&1; then
    result="DOES NOT BUILD"
    broken=$((broken + 1))
  else
    failed=""
    for labels in "-L unit" "-LE unit"; do
      # shellcheck disable=SC2086
      if ! out=$(ctest --test-dir "$work/build" $labels -E "^Mutants[.]" -j"$(nproc)" --stop-on-failure --timeout 600 2>&1 </dev/null); then
        failed=$(echo "$out" | grep -m1 -E '\*\*\*Failed|\*\*\*Exception|Timeout' | sed -E 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: //; s/ \.+.*//')
        break
      fi
    done
    if [[ -n "$failed" ]]; then
      result="killed by $failed"
      killed=$((killed + 1))
    else
      result="SURVIVED"
      survived=$((survived + 1))
    fi
  fi
  mv "$src.orig" "$src"
  touch "$src"  # newer than the mutant's objects, so the next build takes the original again
  printf '%2d  %-60s %s\n' "$n" "$what" "$result"
  report+="$what: $result"$'\n'
done <"$list"
cmake --build "$work/build" -j"$(nproc)" -- --quiet >/dev/null  # back to the unmutated tree
echo "$n mutants: $killed killed, $survived survived, $broken not applied or not built"
[[ $survived -eq 0 && $broken -eq 0 ]]
