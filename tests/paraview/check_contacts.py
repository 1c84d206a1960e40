"""Checks the contact network ParaView read (tools/paraview/render_contacts.py --network-json)
against the particles it read at the same time, and that the image is not blank:
- contacts.pvd lists the times of particles.pvd;
- every array is there with its number of components;
- a vertex cell per wall contact and a line cell per pair: 2 lines + vertices = the particles'
  contact_count summed, each line joining its two particles' centres;
- Newton's third law: each particle's force (particles.pvd) is the sum of its cells' forces,
  +force where it is i, -force where it is j of a line;
- sliding is 0 or 1, and a sliding contact's |F_t| / F_n is its friction coefficient (the scene's
  normal law is clamped, so the Coulomb bound is F_n itself; to 1e-6: the law's flag allows
  1e-9 below the bound, doc/physics.md section 14)."""
import json
import sys

import matplotlib.image as mpimg
import numpy as np

network, png, mu_pair, mu_wall, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
n = json.load(open(network))
t = n["time"]
assert n["times"] == n["particle_times"], "contacts.pvd and particles.pvd list other times"
assert abs(t - n["requested_time"]) < 0.01, f"frame at {t} s, asked for {n['requested_time']} s"
want = {"normal_force": 1, "normal_force_vector": 3, "tangential_force": 3, "force": 3, "normal": 3,
        "contact_point": 3, "overlap": 1, "sliding": 1, "id_i": 1, "id_j": 1, "wall": 1}
for name, comps in want.items():
    assert n["cell_arrays"].get(name) == comps, f"cell array {name}: {n['cell_arrays'].get(name)} components, want {comps}"

cells, parts = n["cells"], n["particles"]
verts = [c for c in cells if c["type"] == 1]
lines = [c for c in cells if c["type"] == 3]
assert len(verts) + len(lines) == len(cells), "a cell is neither a vertex nor a line"
assert all(c["wall"] >= 0 and c["id_j"] == -1 for c in verts), "a vertex that is not a wall contact"
assert all(c["wall"] == -1 and c["id_j"] >= 0 for c in lines), "a line that is not a pair contact"
count = sum(p["contact_count"] for p in parts)
assert 2 * len(lines) + len(verts) == count, f"{len(lines)} lines, {len(verts)} vertices; contact_count sums to {count}"
assert len(lines) > 0 and len(verts) > 0, "no contacts"

by_id = {p["id"]: p for p in parts}
pts = np.array(n["points"])
for c in lines:  # a line joins the centres of i and j
    for end, who in zip(c["points"], ("id_i", "id_j")):
        assert np.abs(pts[end] - np.array(by_id[c[who]]["position"])).max() == 0.0, f"line end {end} is not particle {c[who]}'s centre"
total = {i: np.zeros(3) for i in by_id}
for c in cells:
    total[c["id_i"]] += c["force"]
    if c["id_j"] >= 0:
        total[c["id_j"]] -= c["force"]
worst = max(np.abs(total[i] - np.array(by_id[i]["force"])).max() for i in by_id)
scale = max(np.abs(np.array(p["force"])).max() for p in parts)
assert worst <= tol * scale, f"particle force differs from its contacts' sum by {worst:.3g} N ({worst / scale:.3g} of the largest)"

slide = [c for c in cells if c["sliding"] not in (0, 1)]
assert not slide, "sliding is not 0 or 1"
for c in cells:
    if c["sliding"] and c["normal_force"] > 0:
        mu = mu_wall if c["wall"] >= 0 else mu_pair
        ratio = np.linalg.norm(c["tangential_force"]) / c["normal_force"]
        assert abs(ratio - mu) <= 1e-6 * mu, f"a sliding contact's |F_t|/F_n is {ratio}, not {mu}"

img = mpimg.imread(png)[..., :3]
colours = len(np.unique((img * 255).astype(np.uint8).reshape(-1, 3), axis=0))
assert img.std() > 0.02 and colours > 50, f"image looks blank (std {img.std():.4f}, {colours} colours)"
nslide = sum(c["sliding"] for c in cells)
print(f"ParaView read {len(lines)} pair and {len(verts)} wall contacts at t = {t:.6g} s ({nslide} sliding); "
      f"particle forces = their contacts' sums to {worst:.3g} N ({worst / scale:.3g} of the largest); "
      f"image {img.shape[1]}x{img.shape[0]}, {colours} colours")
