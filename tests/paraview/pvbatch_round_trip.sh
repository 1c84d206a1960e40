#!/usr/bin/env bash
# The user's path, end to end: vdem run writes a series, tools/paraview/render.py opens it in
# ParaView (pvbatch under xvfb-run), renders a frame and reports the positions ParaView read;
# check_render.py compares them with the simulation's trajectory and checks the image.
# Exit 77 (reported by CTest as skipped) where ParaView or Xvfb is missing.
set -euo pipefail
vdem=$1 src=$2 work=$3
for tool in pvbatch xvfb-run; do
  command -v "$tool" > /dev/null || { echo "SKIPPED: $tool not found (tools/install-deps.sh installs it)"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work"
"$vdem" run "$src/data/scenes/dem02.yaml" --output-dir "$work/out"
render() {
  # -a searches for a free display from -n: start each try at a random one, since two xvfb-run
  # -a started together (another test run, CI beside a session) both pick :99.
  xvfb-run -a -n $((100 + RANDOM % 800)) pvbatch "$src/tools/paraview/render.py" "$work/out" --time 0.5 \
    --png "$work/frame.png" --positions-json "$work/positions.json"
}
. "$src/tests/paraview/render_retry.sh"
render_with_retries "$work/render.log"
# Debian's python3, which has python3-matplotlib (a pyenv python3 earlier on PATH may not).
/usr/bin/python3 "$src/tests/paraview/check_render.py" "$work/out/trajectory.csv" "$work/positions.json" \
  "$work/frame.png"
