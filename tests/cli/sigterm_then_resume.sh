#!/usr/bin/env bash
# A run stopped by SIGTERM at a moment nobody chose, then resumed from the checkpoint it wrote
# as it stopped, ends with the trajectory CSV, the .pvd and every frame it lists byte for byte
# those of the uninterrupted run.
set -euo pipefail
vdem=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$vdem" run "$scene" --quiet --output-dir "$work/whole" > "$work/whole.stdout"

# SIGTERM once a frame count drawn at random (printed) has been written: the step it stops at is
# chance. The whole run writes 41 frames in about a second on a free core, so a target among the
# first 20, polled every 10 ms, leaves it half its run to go; a run that still ends first (a
# stalled poller on a loaded machine) is tried again, up to three times.
for attempt in 1 2 3; do
  rm -rf "$work/cut"
  "$vdem" run "$scene" --quiet --output-dir "$work/cut" > "$work/cut.stdout" 2> "$work/cut.stderr" &
  pid=$!
  target=$(( 4 + RANDOM % 17 ))
  echo "attempt $attempt: SIGTERM after frame $target"
  for _ in $(seq 2000); do
    [ "$(ls "$work/cut" 2>/dev/null | grep -c '\.vtp$')" -ge "$target" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.01
  done
  kill -TERM "$pid" 2>/dev/null || true
  set +e
  wait "$pid"
  code=$?
  set -e
  [ "$code" -ne 0 ] && break
  echo "the run ended before the signal"
  [ "$attempt" = 3 ] && exit 1
done
[ "$code" -eq 143 ] || { echo "exit code $code, expected 143"; cat "$work/cut.stderr"; exit 1; }
grep "interrupted by SIGTERM" "$work/cut.stderr" || { echo "no message"; cat "$work/cut.stderr"; exit 1; }
[ -f "$work/cut/checkpoint.h5" ] || { echo "no checkpoint"; exit 1; }
[ -f "$work/cut/trajectory.csv" ] || { echo "the trajectory was not closed under its name"; exit 1; }
if cmp -s "$work/cut/trajectory.csv" "$work/whole/trajectory.csv"; then
  echo "the run ended before the signal: nothing was resumed"; exit 1
fi

"$vdem" run "$scene" --quiet --output-dir "$work/cut" --resume "$work/cut/checkpoint.h5" \
  > "$work/resumed.stdout"
grep "resumed from" "$work/resumed.stdout"
cmp "$work/cut/trajectory.csv" "$work/whole/trajectory.csv"
cmp "$work/cut/particles.pvd" "$work/whole/particles.pvd"
frames=$(grep -o 'file="[^"]*"' "$work/whole/particles.pvd" | sed 's/file="\(.*\)"/\1/')
for f in $frames; do
  cmp "$work/cut/$f" "$work/whole/$f"
done
echo "resumed run identical: $(wc -l < "$work/whole/trajectory.csv") CSV lines, $(echo "$frames" | wc -w) frames"
