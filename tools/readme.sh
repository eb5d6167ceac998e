#!/usr/bin/env bash
# Rewrites the README's generated sections from the testbed itself (a test keeps them equal):
#   <!-- begin: testbed keys --> ... <!-- end: testbed keys -->       build/testbed keys
#   <!-- begin: testbed scenario scenarios/minimal.yaml --> ...         the format, every default
# Run after changing an output key, a scenario key or a default.
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"
keys="$(build/testbed keys)"
format="$(build/testbed scenario scenarios/minimal.yaml | sed "s|$repo/|/path/to/testbed/|g")"
KEYS="$keys" FORMAT="$format" python3 - <<'PY'
import os, re
text = open("README.md").read()
for name, body in (("testbed keys", os.environ["KEYS"] + "\n"),
                   ("testbed scenario scenarios/minimal.yaml", "```yaml\n" + os.environ["FORMAT"] + "\n```\n")):
    begin, end = f"<!-- begin: {name} -->\n", f"<!-- end: {name} -->"
    a, b = text.find(begin), text.find(end)
    if a < 0 or b < a:
        raise SystemExit(f"README.md: no block '{name}'")
    text = text[:a + len(begin)] + body + text[b:]
open("README.md", "w").write(text)
PY
echo "README.md: generated sections rewritten"
