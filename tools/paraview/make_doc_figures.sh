#!/usr/bin/env bash
# Makes doc/images/dem02_paraview_*.png from a fresh run of the DEM02 scene (doc/paraview.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=$(mktemp -d)
./build/apps/vdem run data/scenes/dem02.yaml --output-dir "$out"
# Just before the first impact, and at the apex of the first bounce.
xvfb-run -a pvbatch tools/paraview/render.py "$out" --time 0.28 --size 800x640 \
  --png doc/images/dem02_paraview_impact.png
xvfb-run -a pvbatch tools/paraview/render.py "$out" --time 0.58 --size 800x640 \
  --png doc/images/dem02_paraview_apex.png
rm -rf "$out"
