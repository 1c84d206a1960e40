"""Render a vdem contact network with ParaView: each pair contact a line between the two centres,
coloured by its normal force (force chains), sliding contacts drawn over them in green, wall
contacts as points, the particles as faint spheres.

    xvfb-run -a pvbatch tools/paraview/render_contacts.py out/contact_network --time 3 --png net.png

Optionally writes what ParaView read at that time (--network-json): per contact cell its type,
ids, force and sliding flag, per particle its id, force and contact count, and the array names
and components of both files, which the test suite checks (tests/paraview/check_contacts.py).
"""
import argparse
import json
import os
import sys

from paraview import servermanager
from paraview import simple as pv


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", help="a vdem VTK output folder (holds contacts.pvd, particles.pvd)")
    p.add_argument("--time", type=float, help="simulated time, s (the nearest frame; default the last)")
    p.add_argument("--png", required=True, help="PNG file")
    p.add_argument("--size", default="1000x800", help="image size WIDTHxHEIGHT in pixels")
    p.add_argument("--network-json", help="write the network and particles read at that time")
    return p.parse_args(argv)


def arrays_of(attributes):
    return {attributes.GetArrayName(k): attributes.GetArray(k).GetNumberOfComponents()
            for k in range(attributes.GetNumberOfArrays())}


def network_at(contacts, particles, t):
    contacts.UpdatePipeline(t)
    particles.UpdatePipeline(t)
    c = servermanager.Fetch(contacts)
    p = servermanager.Fetch(particles)
    cd, pd = c.GetCellData(), p.GetPointData()
    cells = []
    for k in range(c.GetNumberOfCells()):
        cells.append({
            "type": c.GetCellType(k),  # 1: vertex (a wall contact), 3: line (a pair)
            "points": [c.GetCell(k).GetPointId(m) for m in range(c.GetCell(k).GetNumberOfPoints())],
            "id_i": int(cd.GetArray("id_i").GetValue(k)),
            "id_j": int(cd.GetArray("id_j").GetValue(k)),
            "wall": int(cd.GetArray("wall").GetValue(k)),
            "force": list(cd.GetArray("force").GetTuple3(k)),
            "normal_force": cd.GetArray("normal_force").GetValue(k),
            "tangential_force": list(cd.GetArray("tangential_force").GetTuple3(k)),
            "sliding": int(cd.GetArray("sliding").GetValue(k)),
        })
    parts = [{"id": int(pd.GetArray("id").GetValue(i)),
              "position": list(p.GetPoint(i)),
              "force": list(pd.GetArray("force").GetTuple3(i)),
              "contact_count": int(pd.GetArray("contact_count").GetValue(i))}
             for i in range(p.GetNumberOfPoints())]
    points = [list(c.GetPoint(i)) for i in range(c.GetNumberOfPoints())]
    return {"cells": cells, "particles": parts, "points": points,
            "cell_arrays": arrays_of(cd), "particle_arrays": arrays_of(pd)}


def cells_between(contacts, array, lo, hi):
    """A threshold filter keeping the cells whose `array` lies in [lo, hi]."""
    f = pv.Threshold(Input=contacts)
    f.Scalars = ["CELLS", array]
    if hasattr(f, "LowerThreshold"):  # newer ParaView; older versions take one range
        f.LowerThreshold, f.UpperThreshold = lo, hi
    else:
        f.ThresholdRange = [lo, hi]
    return f


def main(argv):
    args = parse_args(argv)
    pvd = os.path.join(args.folder, "contacts.pvd")
    ppvd = os.path.join(args.folder, "particles.pvd")
    for f in (pvd, ppvd):
        if not os.path.isfile(f):
            sys.exit(f"render_contacts.py: {f}: no such file (a scene with outputs.vtk.contacts: true writes it)")
    width, height = (int(v) for v in args.size.lower().split("x"))

    contacts = pv.PVDReader(FileName=pvd)
    particles = pv.PVDReader(FileName=ppvd)
    times = list(contacts.TimestepValues) if contacts.TimestepValues else [0.0]
    ptimes = list(particles.TimestepValues) if particles.TimestepValues else [0.0]
    t = times[-1] if args.time is None else min(times, key=lambda s: abs(s - args.time))

    view = pv.CreateView("RenderView")
    view.ViewSize = [width, height]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0

    glyph = pv.Glyph(Input=particles, GlyphType="Sphere")
    glyph.ScaleArray = ["POINTS", "radius"]
    glyph.ScaleFactor = 2.0
    glyph.OrientationArray = ["POINTS", "No orientation array"]
    glyph.GlyphMode = "All Points"
    gdisplay = pv.Show(glyph, view)
    gdisplay.ColorArrayName = ["POINTS", ""]
    gdisplay.DiffuseColor = [0.7, 0.7, 0.75]
    gdisplay.Opacity = 0.15

    # The pair contacts (lines), coloured by the normal force.
    lines = cells_between(contacts, "wall", -1.5, -0.5)
    ldisplay = pv.Show(lines, view)
    ldisplay.SetRepresentationType("Wireframe")
    ldisplay.LineWidth = 5.0
    pv.ColorBy(ldisplay, ("CELLS", "normal_force"))
    lut = pv.GetColorTransferFunction("normal_force")
    lut.ApplyPreset("Inferno (matplotlib)", True)
    contacts.UpdatePipeline(t)
    lo, hi = contacts.CellData["normal_force"].GetRange()
    lut.RescaleTransferFunction(0.0, hi if hi > 0.0 else 1.0)
    ldisplay.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "normal force (N)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]

    # Sliding contacts (lines and wall points) drawn over them in green.
    sliding = cells_between(contacts, "sliding", 0.5, 1.5)
    sdisplay = pv.Show(sliding, view)
    sdisplay.SetRepresentationType("Wireframe")
    sdisplay.ColorArrayName = ["CELLS", ""]
    sdisplay.AmbientColor = sdisplay.DiffuseColor = [0.1, 0.85, 0.2]
    sdisplay.LineWidth = 3.0
    sdisplay.PointSize = 8.0
    sdisplay.RenderPointsAsSpheres = 1

    # Wall contacts: their points, in blue where they stick.
    walls = cells_between(contacts, "wall", -0.5, 1e9)
    wdisplay = pv.Show(walls, view)
    wdisplay.SetRepresentationType("Points")
    wdisplay.ColorArrayName = ["CELLS", ""]
    wdisplay.AmbientColor = wdisplay.DiffuseColor = [0.1, 0.3, 0.9]
    wdisplay.PointSize = 6.0
    wdisplay.RenderPointsAsSpheres = 1

    label = pv.Text(Text=f"t = {t:.3f} s: contact network (green: sliding, blue: wall contacts)")
    tdisplay = pv.Show(label, view)
    tdisplay.Color = [0.0, 0.0, 0.0]
    tdisplay.WindowLocation = "Upper Left Corner"
    tdisplay.FontSize = 14

    view.ViewTime = t
    view.CameraPosition = [0.6, -1.0, 0.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    pv.ResetCamera(view)
    pv.Render(view)
    pv.SaveScreenshot(args.png, view, ImageResolution=[width, height])
    print(f"render_contacts.py: t = {t:.6g} s -> {args.png}")
    if args.network_json:
        out = network_at(contacts, particles, t)
        out.update({"time": t, "requested_time": args.time, "times": times, "particle_times": ptimes})
        with open(args.network_json, "w") as f:
            json.dump(out, f)
        print(f"render_contacts.py: network at t = {t:.9g} s -> {args.network_json}")
    return 0


if __name__ == "__main__":
    code = main(sys.argv[1:])
    sys.stdout.flush()
    # ParaView 5.11 under Xvfb fails with GLXBadContext while tearing its render window down at
    # exit, after the image is saved (doc/paraview.md): leave without the teardown.
    os._exit(code)
