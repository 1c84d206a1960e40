#!/usr/bin/env bash
# Makes doc/images/dem02_paraview_*.png from a fresh run of the DEM02 scene, and
# doc/images/contact_network_*.png from one of data/scenes/contact_network.yaml
# (doc/paraview.md).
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
# The contact network of the frictional bed settling and at rest (doc/paraview.md, "The contact
# network").
out=$(mktemp -d)
./build/apps/vdem run --quiet data/scenes/contact_network.yaml --output-dir "$out"
xvfb-run -a pvbatch tools/paraview/render_contacts.py "$out" --time 0.15 --size 800x640 \
  --png doc/images/contact_network_settling.png
xvfb-run -a pvbatch tools/paraview/render_contacts.py "$out" --time 3 --size 800x640 \
  --png doc/images/contact_network_rest.png
rm -rf "$out"
