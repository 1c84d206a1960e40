#!/usr/bin/env python3
"""Writes a flat triangulated floor as an ASCII STL file: the square [x0, x0 + size] x
[y0, y0 + size] at height z, in n x n cells, each cut into two triangles along diagonals that
alternate from cell to cell, so that every other vertex holds eight triangles (the centre does,
for even n) and the others four.

data/meshes/dem02_floor.stl, the floor of DEM02's mesh_floor variant, is
    python3 tools/meshes/make_floor_stl.py --size 1 --cells 8 data/meshes/dem02_floor.stl
"""
import argparse


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("output")
    ap.add_argument("--size", type=float, default=1.0, help="side of the square, m")
    ap.add_argument("--cells", type=int, default=8, help="cells along each side")
    ap.add_argument("--origin", type=float, nargs=3, default=[0.0, 0.0, 0.0],
                    help="the square's corner (x0, y0) and height z, m")
    a = ap.parse_args()
    n, h = a.cells, a.size / a.cells
    x0, y0, z = a.origin

    def v(i, j):
        return (x0 + h * i, y0 + h * j, z)

    facets = []
    for j in range(n):
        for i in range(n):
            if (i + j) % 2 == 0:
                facets += [(v(i, j), v(i + 1, j), v(i + 1, j + 1)),
                           (v(i, j), v(i + 1, j + 1), v(i, j + 1))]
            else:
                facets += [(v(i, j), v(i + 1, j), v(i, j + 1)),
                           (v(i + 1, j), v(i + 1, j + 1), v(i, j + 1))]
    with open(a.output, "w") as out:
        out.write("solid floor\n")
        for f in facets:
            out.write("  facet normal 0 0 1\n    outer loop\n")
            for p in f:
                out.write("      vertex {!r} {!r} {!r}\n".format(*p))
            out.write("    endloop\n  endfacet\n")
        out.write("endsolid floor\n")


if __name__ == "__main__":
    main()
