#!/usr/bin/env bash
# Moving walls as a user sees them: vdem run writes data/scenes/vibrated_bed.yaml's series, pvbatch
# opens its walls.pvd and check_moving_walls.py checks each frame's walls against their motion;
# render.py then draws a frame with the walls where they stand.
# Exit 77 (reported by CTest as skipped) where ParaView or Xvfb is missing.
set -euo pipefail
vdem=$1 src=$2 work=$3
for tool in pvbatch xvfb-run; do
  command -v "$tool" > /dev/null || { echo "SKIPPED: $tool not found (tools/install-deps.sh installs it)"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work"
"$vdem" run --quiet "$src/data/scenes/vibrated_bed.yaml" --output-dir "$work/out"
render() {
  xvfb-run -a -n $((100 + RANDOM % 800)) pvbatch "$src/tests/paraview/check_moving_walls.py" "$work/out" &&
    xvfb-run -a -n $((100 + RANDOM % 800)) pvbatch "$src/tools/paraview/render.py" "$work/out" --time 0.2 \
      --png "$work/frame.png"
}
. "$src/tests/paraview/render_retry.sh"
render_with_retries "$work/render.log"
cat "$work/render.log"
test -s "$work/frame.png"
