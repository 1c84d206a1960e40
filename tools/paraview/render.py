"""Render a vdem output folder with ParaView: particles at their true size, coloured by speed,
inside the walls.

    xvfb-run -a pvbatch tools/paraview/render.py out/dem02 --time 0.5 --png frame.png
    xvfb-run -a pvbatch tools/paraview/render.py out/dem02 --all --png frames/   # every frame

Optionally writes the particle positions that ParaView read at that time (--positions-json),
which the test suite compares with the simulation's own state.
"""
import argparse
import json
import math
import os
import sys

from paraview import servermanager
from paraview import simple as pv


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", help="a vdem VTK output folder (holds particles.pvd, walls.vtp or walls.pvd)")
    which = p.add_mutually_exclusive_group()
    which.add_argument("--time", type=float, help="simulated time, s (the nearest frame)")
    which.add_argument("--frame", type=int, help="frame index (0 = first)")
    which.add_argument("--all", action="store_true", help="render every frame")
    p.add_argument("--png", required=True, help="PNG file, or a folder with --all")
    p.add_argument("--size", default="1000x800", help="image size WIDTHxHEIGHT in pixels")
    p.add_argument("--positions-json", help="write the particle positions read at that time")
    return p.parse_args(argv)


def frame_time(times, args):
    if args.frame is not None:
        if not 0 <= args.frame < len(times):
            sys.exit(f"render.py: --frame {args.frame} is outside 0..{len(times) - 1}")
        return times[args.frame]
    if args.time is not None:
        return min(times, key=lambda t: abs(t - args.time))
    return times[-1]


def speed_range(reader, times):
    # One colour scale for the whole series, so colours compare across frames.
    hi = 0.0
    for t in times:
        reader.UpdatePipeline(t)
        rng = reader.PointData["speed"].GetRange()
        hi = max(hi, rng[1])
    return 0.0, hi if hi > 0.0 else 1.0


def positions_at(reader, t):
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    ids = data.GetPointData().GetArray("id")
    out = []
    for i in range(data.GetNumberOfPoints()):
        x, y, z = data.GetPoint(i)
        out.append({"id": int(ids.GetValue(i)), "position": [x, y, z]})
    return out


def main(argv):
    args = parse_args(argv)
    pvd = os.path.join(args.folder, "particles.pvd")
    walls_file = os.path.join(args.folder, "walls.vtp")
    if not os.path.isfile(pvd):
        sys.exit(f"render.py: {pvd}: no such file (run vdem run SCENE first)")
    width, height = (int(v) for v in args.size.lower().split("x"))

    reader = pv.PVDReader(FileName=pvd)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    view = pv.CreateView("RenderView")
    view.ViewSize = [width, height]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = [0.0, 0.0, 0.0]

    # Glyph: ParaView's sphere glyph has radius 0.5, so scaling by the radius array times 2
    # draws each particle at its true radius.
    glyph = pv.Glyph(Input=reader, GlyphType="Sphere")
    glyph.ScaleArray = ["POINTS", "radius"]
    glyph.ScaleFactor = 2.0
    glyph.OrientationArray = ["POINTS", "No orientation array"]
    glyph.GlyphMode = "All Points"
    glyph.GlyphType.ThetaResolution = 32
    glyph.GlyphType.PhiResolution = 32
    gdisplay = pv.Show(glyph, view)
    pv.ColorBy(gdisplay, ("POINTS", "speed"))
    lut = pv.GetColorTransferFunction("speed")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(*speed_range(reader, times))
    gdisplay.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "speed (m/s)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    label = pv.Text(Text="")
    ldisplay = pv.Show(label, view)
    ldisplay.Color = [0.0, 0.0, 0.0]
    ldisplay.WindowLocation = "Upper Left Corner"
    ldisplay.FontSize = 14

    # Walls that move are a series of their own (walls.pvd), which follows the view's time.
    moving_walls = os.path.join(args.folder, "walls.pvd")
    if os.path.isfile(walls_file) or os.path.isfile(moving_walls):
        walls = (pv.PVDReader(FileName=moving_walls) if os.path.isfile(moving_walls)
                 else pv.XMLPolyDataReader(FileName=[walls_file]))
        wdisplay = pv.Show(walls, view)
        wdisplay.Representation = "Surface With Edges"
        wdisplay.AmbientColor = wdisplay.DiffuseColor = [0.75, 0.75, 0.8]
        wdisplay.EdgeColor = [0.2, 0.2, 0.3]
        wdisplay.Opacity = 0.25
        wdisplay.ColorArrayName = ["POINTS", ""]

    # Look from the side (along +y), z up, framing the walls and particles.
    view.CameraPosition = [0.0, -1.0, 0.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ViewTime = times[0]
    pv.ResetCamera(view)
    view.CameraPosition = [view.CameraFocalPoint[0] + 0.3 * (view.CameraPosition[1] - view.CameraFocalPoint[1]),
                           view.CameraPosition[1], view.CameraFocalPoint[2] + 0.25 * abs(view.CameraPosition[1] - view.CameraFocalPoint[1])]
    pv.ResetCamera(view)

    def render(t, png):
        view.ViewTime = t
        label.Text = f"t = {t:.3f} s"
        pv.Render(view)
        pv.SaveScreenshot(png, view, ImageResolution=[width, height])
        print(f"render.py: t = {t:.6g} s -> {png}")

    if args.all:
        os.makedirs(args.png, exist_ok=True)
        digits = max(4, int(math.log10(max(1, len(times)))) + 1)
        for i, t in enumerate(times):
            render(t, os.path.join(args.png, f"frame_{i:0{digits}d}.png"))
        return 0

    t = frame_time(times, args)
    render(t, args.png)
    if args.positions_json:
        with open(args.positions_json, "w") as f:
            json.dump({"requested_time": args.time, "time": t, "particles": positions_at(reader, t)}, f)
        print(f"render.py: positions at t = {t:.9g} s -> {args.positions_json}")
    return 0


if __name__ == "__main__":
    code = main(sys.argv[1:])
    # ParaView 5.11 under Xvfb fails with GLXBadContext while tearing its render window down at
    # interpreter exit, after every image is saved; leave without that teardown.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
