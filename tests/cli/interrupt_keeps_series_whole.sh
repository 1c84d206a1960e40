#!/usr/bin/env bash
# SIGINT (Ctrl-C) or SIGTERM in the middle of a run: vdem stops between steps, exits 130 or 143
# (128 + the signal), says so, and leaves a .pvd whose every listed frame exists and is a whole
# VTK file, the last one the state it stopped at. The frames counted are the particle frames
# (walls.vtp is not one), and the listing is compared with what existed when the signal went:
# a signal that lands between a frame's file and the check after it stops the run at that
# frame's step, which then is not written twice. The end state (outputs.end_state) is the
# state it stopped at too: its header's time, and the one particle.
set -euo pipefail
vdem=$1 scene=$2 work=$3 signal=${4:-INT}
case "$signal" in INT) expected=130 ;; TERM) expected=143 ;; *) echo "signal $signal?"; exit 2 ;; esac
rm -rf "$work" && mkdir -p "$work"
"$vdem" run "$scene" --output-dir "$work/out" > "$work/stdout" 2> "$work/stderr" &
pid=$!
frames_now() { ls "$work/out" 2>/dev/null | grep -c '^particles_[0-9]*\.vtp$' || true; }
for _ in $(seq 600); do # wait until a few frames exist, at most 60 s (a sanitizer build is slow)
  [ "$(frames_now)" -gt 5 ] && break
  sleep 0.1
done
seen=$(frames_now)
kill -"$signal" "$pid"
set +e
wait "$pid"
code=$?
set -e
[ "$code" -eq "$expected" ] || { echo "exit code $code, expected $expected"; cat "$work/stderr"; exit 1; }
grep -q "interrupted by SIG$signal" "$work/stderr" || { echo "no 'interrupted' message"; exit 1; }
[ "$seen" -gt 5 ] || { echo "only $seen frames after 60 s: the run is too slow to test"; exit 1; }
/usr/bin/python3 - "$work/out/particles.pvd" "$seen" "$work/stderr" <<'PY'
import os, re, sys, xml.etree.ElementTree as ET
pvd, seen = sys.argv[1], int(sys.argv[2])
frames = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
assert len(frames) >= seen, f"{len(frames)} frames listed, {seen} existed when the signal went"
# The last frame is the state the run stopped at (stderr gives its time to 9 digits).
stop = float(re.search(r"interrupted by SIG\w+ at t = (\S+) s", open(sys.argv[3]).read()).group(1))
last = float(frames[-1].get("timestep"))
assert abs(last - stop) <= 1e-8 * abs(stop), f"last frame at t = {last}, stopped at t = {stop}"
for ds in frames:
    f = os.path.join(os.path.dirname(pvd), ds.get("file"))
    with open(f, "rb") as fh:
        tail = fh.read()[-64:]
    assert b"</VTKFile>" in tail, f"{f} is not a whole VTK file"
end = open(os.path.join(os.path.dirname(pvd), "end_state.txt")).read()
t_end = float(re.search(r"^# vdem end state of .* at t = (\S+) s \(step \d+\): 1 particle$", end,
                        re.M).group(1))
assert abs(t_end - stop) <= 1e-8 * abs(stop), f"end state at t = {t_end}, stopped at t = {stop}"
rows = [l.split() for l in end.splitlines() if l and not l.startswith("#")]
assert len(rows) == 1 and len(rows[0]) == 9 and rows[0][7:] == ["s", "0"], rows
assert 0.1 <= float(rows[0][2]) <= 0.9, f"the particle is not in its box: {rows[0]}"
leftovers = [f for f in os.listdir(os.path.dirname(pvd)) if f.endswith(".part")]
assert not leftovers, f"temporaries left: {leftovers}"
print(f"{len(frames)} frames listed, all present and whole; the end state at t = {t_end} s")
PY
