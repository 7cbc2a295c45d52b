#!/usr/bin/env python3
"""Planar domains and metric files for the feature-conformity benchmark.

    make_planar_inputs.py OUT_DIR

writes into OUT_DIR:
  square.off              the unit square [0,1]^2 as a 160 x 160 grid (z = 0), 51,200 triangles
  square_circular.tensor  the circular field of Eq. 31 (stretch 1 at the centre to 10 at the corners)
  square_fig5.tensor      diag(1000^2, 1) (paper, Fig. 5)
  square_fig6.tensor      diag(Stretch(x)^2, 1), Stretch from 1 at x = 0 to 100 at x = 1 (Fig. 6)
  lshape.off              an L-shaped domain with a square hole (grid of step 1/80)
  lshape_circular.tensor  the circular field on it
Tensor files are FORMATS.md section 1, planar: "m00 m01 m11" per vertex.
"""
import math
import os
import sys


def rect_grid(nx, ny, width, height, keep):
    """Vertices of the (nx+1) x (ny+1) grid of [0,width] x [0,height] and the triangles of
    the cells kept by keep(i, j)."""
    idx = {}
    verts = []
    tris = []
    for j in range(ny):
        for i in range(nx):
            if not keep(i, j):
                continue
            corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            for c in corners:
                if c not in idx:
                    idx[c] = len(verts)
                    verts.append((width * c[0] / nx, height * c[1] / ny))
            a, b, c, d = (idx[x] for x in corners)
            # alternate diagonals so that the grid has no preferred direction
            if (i + j) % 2 == 0:
                tris += [(a, b, c), (a, c, d)]
            else:
                tris += [(a, b, d), (b, c, d)]
    return verts, tris


def grid(n, keep):
    """Vertices of the (n+1)^2 grid of [0,1]^2 and the triangles of the cells kept by keep(i, j)."""
    return rect_grid(n, n, 1.0, 1.0, keep)


def write_off(path, verts, tris):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(tris)))
        for x, y in verts:
            f.write("%.17g %.17g 0\n" % (x, y))
        for t in tris:
            f.write("3 %d %d %d\n" % t)


def circular(x, y):
    """Eq. 31: R^T diag(Stretch^2, 1) R, R the polar frame around (0.5, 0.5) (rows: the
    tangent of the circle, the radial direction), Stretch from 1 at the centre to 10 at the
    corners; short edges across the circles."""
    dx, dy = x - 0.5, y - 0.5
    r = math.hypot(dx, dy)
    stretch = 1.0 + 9.0 * r / math.sqrt(0.5)
    if r == 0.0:
        return (1.0, 0.0, 1.0)
    c, s = dx / r, dy / r
    t = (-s, c)      # tangent
    n = (c, s)       # radial
    a, b = 1.0, stretch * stretch   # along the circles 1, across them Stretch^2
    return (a * t[0] * t[0] + b * n[0] * n[0], a * t[0] * t[1] + b * n[0] * n[1],
            a * t[1] * t[1] + b * n[1] * n[1])


def write_tensors(path, verts, field):
    with open(path, "w") as f:
        for x, y in verts:
            f.write("%.17g %.17g %.17g\n" % field(x, y))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    v, t = grid(160, lambda i, j: True)
    write_off(os.path.join(out, "square.off"), v, t)
    write_tensors(os.path.join(out, "square_circular.tensor"), v, circular)
    write_tensors(os.path.join(out, "square_fig5.tensor"), v, lambda x, y: (1e6, 0.0, 1.0))
    write_tensors(os.path.join(out, "square_fig6.tensor"), v, lambda x, y: ((1.0 + 99.0 * x) ** 2, 0.0, 1.0))
    # L: the unit square without its top-right quarter, with a hole [0.15, 0.35]^2
    n = 80
    def keep(i, j):
        if i >= n // 2 and j >= n // 2:
            return False
        return not (12 <= i < 28 and 12 <= j < 28)
    v, t = grid(n, keep)
    write_off(os.path.join(out, "lshape.off"), v, t)
    write_tensors(os.path.join(out, "lshape_circular.tensor"), v, circular)


if __name__ == "__main__":
    main()
