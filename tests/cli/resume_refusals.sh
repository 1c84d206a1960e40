#!/usr/bin/env bash
# --resume refuses, with one line naming the checkpoint and what differs (exit 2), a checkpoint
# of another scene and a file that is not a checkpoint; it accepts its own scene with a later
# end_time, and the run so continued ends as the longer run does, byte for byte.
set -euo pipefail
vdem=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
sed 's/^end_time: .*/end_time: 0.6/' "$scene" > "$work/short.yaml"
sed 's/^end_time: .*/end_time: 1.2/' "$scene" > "$work/long.yaml"
sed 's/k_n: 5.0e5/k_n: 6.0e5/' "$work/short.yaml" > "$work/stiffer.yaml"
"$vdem" run "$work/short.yaml" --quiet --output-dir "$work/continued" > /dev/null
ckpt=$work/continued/checkpoint.h5
[ -f "$ckpt" ] || { echo "no checkpoint at the end of the run"; exit 1; }

expect_refusal() { # expected stderr (a regex), then the arguments of vdem run
  local regex=$1; shift
  set +e
  "$vdem" run "$@" --quiet > "$work/out" 2> "$work/err"
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "exit $code, expected 2: $*"; cat "$work/err"; exit 1; }
  [ "$(wc -l < "$work/err")" -eq 1 ] || { echo "not one line:"; cat "$work/err"; exit 1; }
  grep -Eq "$regex" "$work/err" || { echo "stderr does not match $regex:"; cat "$work/err"; exit 1; }
  cat "$work/err"
}
expect_refusal "^error: $ckpt: scene_fingerprint: written for another scene \(.*short\.yaml\): its 'contact' differs in .*stiffer\.yaml$" \
  "$work/stiffer.yaml" --output-dir "$work/stiffer" --resume "$ckpt"
expect_refusal "^error: $work/short.yaml: \(file\): is not an HDF5 file, so not a vdem checkpoint$" \
  "$work/short.yaml" --output-dir "$work/x" --resume "$work/short.yaml"
expect_refusal "^error: $work/none.h5: \(file\): does not exist$" \
  "$work/short.yaml" --output-dir "$work/x" --resume "$work/none.h5"

# The same scene with a later end_time goes on from the last state.
"$vdem" run "$work/long.yaml" --quiet --output-dir "$work/continued" --resume "$ckpt" > /dev/null
"$vdem" run "$work/long.yaml" --quiet --output-dir "$work/long" > /dev/null
cmp "$work/continued/trajectory.csv" "$work/long/trajectory.csv"
cmp "$work/continued/particles.pvd" "$work/long/particles.pvd"
echo "continued to a later end_time: the trajectory and series of the longer run"
