#!/usr/bin/env bash
# From a fresh clone: install what is missing, build, and run the main job (the DEM02
# verification with its report, and the DEM02 scene's output).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset default
cmake --build --preset default
./build/apps/vdem verify DEM02
./build/apps/vdem run data/scenes/dem02.yaml
echo
echo "Open out/dem02/particles.pvd and out/dem02/walls.vtp in ParaView (doc/paraview.md), or render:"
echo "  xvfb-run -a pvbatch tools/paraview/render.py out/dem02 --time 0.28 --png out/dem02/frame.png"
