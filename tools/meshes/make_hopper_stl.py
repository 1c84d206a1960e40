#!/usr/bin/env python3
"""Writes a hopper as a binary STL file: a vertical cylinder of radius R from height z1 to z2 on
top of a cone narrowing from R at z1 to the orifice radius r0 at z0, both of `facets` flat facets
round the axis (each a quad of two triangles), open at the top and at the orifice.

data/meshes/hopper.stl, the hopper of data/scenes/mesh_hopper.yaml, is
    python3 tools/meshes/make_hopper_stl.py data/meshes/hopper.stl
"""
import argparse
import math
import struct


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("output")
    ap.add_argument("--radius", type=float, default=0.03, help="R, m")
    ap.add_argument("--orifice", type=float, default=0.009, help="r0, m")
    ap.add_argument("--heights", type=float, nargs=3, default=[0.0, 0.04, 0.13],
                    help="z0 (orifice), z1 (top of the cone), z2 (top of the cylinder), m")
    ap.add_argument("--facets", type=int, default=48)
    a = ap.parse_args()
    z0, z1, z2 = a.heights
    rings = [(a.orifice, z0), (a.radius, z1), (a.radius, z2)]

    def point(k, ring):
        r, z = rings[ring]
        phi = 2.0 * math.pi * (k % a.facets) / a.facets
        return (r * math.cos(phi), r * math.sin(phi), z)

    triangles = []
    for ring in range(len(rings) - 1):
        for k in range(a.facets):
            p00, p10 = point(k, ring), point(k + 1, ring)
            p01, p11 = point(k, ring + 1), point(k + 1, ring + 1)
            triangles += [(p00, p10, p11), (p00, p11, p01)]
    with open(a.output, "wb") as out:
        out.write(b"hopper: tools/meshes/make_hopper_stl.py".ljust(80, b" "))
        out.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            out.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for p in t:
                out.write(struct.pack("<3f", *p))
            out.write(struct.pack("<H", 0))


if __name__ == "__main__":
    main()
