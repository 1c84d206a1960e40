"""ParaView reads the walls of data/scenes/vibrated_bed.yaml as the series vdem wrote: at every
frame of walls.pvd, the floor (wall_index 0) stands at z = A sin(2 pi f t) and the paddle's
corner that stands at (0.015, 0, 0.007) at t = 0 has turned about z by 5 rad/s x t; each to
1e-9 m. Run by
pvbatch: check_moving_walls.py OUTPUT_FOLDER
"""
import math
import os
import sys

from paraview import servermanager
from paraview import simple as pv

folder = sys.argv[1]
reader = pv.PVDReader(FileName=os.path.join(folder, "walls.pvd"))
times = list(reader.TimestepValues)
assert len(times) == 41, f"{len(times)} frames of walls, expected 41"
amplitude, frequency, omega = 0.0012, 25.0, 5.0
worst = 0.0
for t in times:
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    index = data.GetCellData().GetArray("wall_index")
    floor = amplitude * math.sin(2.0 * math.pi * frequency * t)
    corner = (0.015 * math.cos(omega * t), 0.015 * math.sin(omega * t), 0.007)
    found_floor = found_corner = False
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        points = [data.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
        if int(index.GetValue(c)) == 0:
            off = max(abs(p[2] - floor) for p in points)
            worst = max(worst, off)
            found_floor = off < 1e-9
        else:
            found_corner = found_corner or any(math.dist(p, corner) < 1e-9 for p in points)
    assert found_floor, f"t = {t}: the floor is not at z = {floor}"
    assert found_corner, f"t = {t}: no paddle corner at {corner}"
print(f"ParaView read {len(times)} frames of walls.pvd; floor within {worst:.3g} m of "
      f"A sin(2 pi f t), the paddle's corner turned at {omega} rad/s")
