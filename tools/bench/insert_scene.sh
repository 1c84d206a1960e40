#!/usr/bin/env bash
# A whole scene of N inserted spheres (r = 1 mm, solid fraction 0.2, in a box of walls) run for
# 10 steps: wall time and peak memory of loading, inserting, the start checks, composing and the
# first neighbour list (doc/performance.md, "Inserting particles").
# Usage: tools/bench/insert_scene.sh [VDEM] [N]   (defaults: build/apps/vdem, 1000000)
set -euo pipefail
vdem=${1:-build/apps/vdem} n=${2:-1000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
side=$(python3 -c "import math; print(f'{($n * 4 / 3 * math.pi * 1e-9 / 0.2) ** (1 / 3):.6g}')")
cat > "$work/scene.yaml" <<YAML
gravity: [0, 0, -9.81]
materials: [{name: glass, density: 2500}]
contact: {k_n: 1.0e5, e_n: 0.8}
walls: [{box: {min: [0, 0, 0], max: [$side, $side, $side]}}]
insert:
  - region: {box: {min: [0, 0, 0], max: [$side, $side, $side]}}
    count: $n
    radius: 0.001
    material: glass
integrator: velocity_verlet
time_step: {value: 1.0e-6}
end_time: 1.0e-5
YAML
/usr/bin/time -v "$vdem" run "$work/scene.yaml" --quiet 2>&1 |
  grep -E "finished|more particles|Elapsed \(wall|Maximum resident"
