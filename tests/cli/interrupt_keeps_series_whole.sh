#!/usr/bin/env bash
# SIGINT (Ctrl-C) or SIGTERM in the middle of a run: vdem stops between steps, exits 130 or 143
# (128 + the signal), says so, and leaves a .pvd whose every listed frame exists and is a whole
# VTK file, the last one the state it stopped at.
set -euo pipefail
vdem=$1 scene=$2 work=$3 signal=${4:-INT}
case "$signal" in INT) expected=130 ;; TERM) expected=143 ;; *) echo "signal $signal?"; exit 2 ;; esac
rm -rf "$work" && mkdir -p "$work"
"$vdem" run "$scene" --output-dir "$work/out" > "$work/stdout" 2> "$work/stderr" &
pid=$!
for _ in $(seq 100); do # wait until a few frames exist, at most 10 s
  [ "$(ls "$work/out" 2>/dev/null | grep -c '\.vtp$')" -gt 5 ] && break
  sleep 0.1
done
kill -"$signal" "$pid"
set +e
wait "$pid"
code=$?
set -e
[ "$code" -eq "$expected" ] || { echo "exit code $code, expected $expected"; cat "$work/stderr"; exit 1; }
grep -q "interrupted by SIG$signal" "$work/stderr" || { echo "no 'interrupted' message"; exit 1; }
/usr/bin/python3 - "$work/out/particles.pvd" <<'PY'
import os, sys, xml.etree.ElementTree as ET
pvd = sys.argv[1]
frames = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
assert len(frames) > 5, f"only {len(frames)} frames listed"
for ds in frames:
    f = os.path.join(os.path.dirname(pvd), ds.get("file"))
    with open(f, "rb") as fh:
        tail = fh.read()[-64:]
    assert b"</VTKFile>" in tail, f"{f} is not a whole VTK file"
leftovers = [f for f in os.listdir(os.path.dirname(pvd)) if f.endswith(".part")]
assert not leftovers, f"temporaries left: {leftovers}"
print(f"{len(frames)} frames listed, all present and whole")
PY
