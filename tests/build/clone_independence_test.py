"""No compile but the two source_paths units names the checkout, so that a fresh clone of a commit
in another folder takes its objects from the compiler cache (CMakeLists.txt, README "Performance").

    clone_independence_test.py SOURCE_DIR BINARY_DIR [--commands-only]

Reads BINARY_DIR/compile_commands.json: no definition (-D) may hold SOURCE_DIR, and each command
maps SOURCE_DIR out of __FILE__ and the debug information (-ffile-prefix-map). Then reads every
object file the build made: none may hold SOURCE_DIR's bytes. --commands-only (the sanitizer
build) skips the objects: AddressSanitizer records each instrumented global's file in the object,
as the compiler reached it, without the prefix map; those names are not part of what the cache
compares, so a clone still compiles from the cache, and a report names the file where the cached
object was first compiled."""
import json
import pathlib
import shlex
import sys

source, binary = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
commands_only = "--commands-only" in sys.argv[3:]
allowed = {"source_paths.cpp"}  # the checkout's paths live there, compiled apart
failures = []

commands = json.loads((binary / "compile_commands.json").read_text())
if not commands:
    failures.append(f"{binary}/compile_commands.json: no compile commands")
for entry in commands:
    if pathlib.Path(entry["file"]).name in allowed:
        continue
    args = shlex.split(entry["command"])
    for a in args:
        if a.startswith("-D") and str(source) in a:
            failures.append(f"{entry['file']}: the definition {a} names the checkout")
    if f"-ffile-prefix-map={source}/=" not in args:
        failures.append(f"{entry['file']}: compiled without -ffile-prefix-map={source}/=")

needle = str(source).encode()
objects = [] if commands_only else [o for o in binary.rglob("*.o") if o.name.removesuffix(".o") not in allowed]
if not objects and not commands_only:
    failures.append(f"{binary}: no object files")
for o in objects:
    if needle in o.read_bytes():
        failures.append(f"{o}: holds the checkout's path {source}")

for f in failures:
    print(f)
print(f"{len(commands)} compile commands, {len(objects)} object files read, {len(failures)} failures")
sys.exit(1 if failures else 0)
