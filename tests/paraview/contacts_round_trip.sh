#!/usr/bin/env bash
# The contact network, end to end: vdem run writes data/scenes/contact_network.yaml's series with
# outputs.vtk.contacts; tools/paraview/render_contacts.py opens contacts.pvd and particles.pvd in
# ParaView (pvbatch under xvfb-run), renders the network at time T and reports what it read;
# check_contacts.py checks the arrays, the cells against the particles' contact counts and
# forces, and the image. Exit 77 (reported by CTest as skipped) where ParaView or Xvfb is missing.
# Usage: contacts_round_trip.sh VDEM SOURCE_DIR WORK_DIR T TOLERANCE
set -euo pipefail
vdem=$1 src=$2 work=$3 time=$4 tol=$5
for tool in pvbatch xvfb-run; do
  command -v "$tool" > /dev/null || { echo "SKIPPED: $tool not found (tools/install-deps.sh installs it)"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work"
"$vdem" run --quiet "$src/data/scenes/contact_network.yaml" --output-dir "$work/out"
render() {
  # A random first display for xvfb-run -a (see pvbatch_round_trip.sh).
  xvfb-run -a -n $((100 + RANDOM % 800)) pvbatch "$src/tools/paraview/render_contacts.py" "$work/out" \
    --time "$time" --png "$work/contacts.png" --network-json "$work/network.json"
}
. "$src/tests/paraview/render_retry.sh"
render_with_retries "$work/render.log"
# The scene's friction coefficients: pairs 0.5, walls 0.3.
/usr/bin/python3 "$src/tests/paraview/check_contacts.py" "$work/network.json" "$work/contacts.png" 0.5 0.3 "$tol"
