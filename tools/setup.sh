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
