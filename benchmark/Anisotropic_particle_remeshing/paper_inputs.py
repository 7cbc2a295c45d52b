#!/usr/bin/env python3
"""Inputs of reproduce_paper.sh (the experiments of Zhong et al. 2013), plain python3.

    paper_inputs.py KIND OUT_DIR [ARGS...]

KIND:
  fig4 OUT_DIR              square60.off (the unit square as a 60 x 60 grid, 7,200 triangles)
                            and fig4.tensor: diag(Stretch(x)^2, 1), Stretch(x) = 0.577 (9/0.577)^x,
                            the range [0.577, 9] of Fig. 4 (the input of the manual's
                            doc/.../fig/make_force_figures.py)
  square OUT_DIR NX NY      squareNXxNY.off (the unit square as an NX x NY grid, 2 NX NY
                            triangles; 190 x 134 gives the 50,920 triangles of Fig. 15) with
                            squareNXxNY_circular.tensor (Eq. 31, make_planar_inputs.circular)
  plate OUT_DIR             plate.off: the rectangle [0, 2] x [0, 1] as a 200 x 100 grid with
                            five square holes, and plate_combined.tensor: the combined field
                            of Fig. 7 (left: isotropic density rho I, rho from 1 to 100;
                            right: the circular field of Stretch 1 to 10 around (1.5, 0.5);
                            blended linearly over 0.9 <= x <= 1.1), and plate_combined.root: the
                            same field as a designed root Q = S R per vertex (Sec. 2.1; R the
                            polar frame around (1.5, 0.5) everywhere, S = diag(s_radial,
                            s_tangent) with Q^T Q the tensor of plate_combined.tensor), for
                            --metric root:PATH (Fig. 8: Q against Q' = sqrt(M))
  ellipsoid OUT_DIR A LEVEL NAME
                            NAME.off: the ellipsoid (A, 1, 1) as the image of the level-LEVEL
                            icosphere (10 4^LEVEL + 2 vertices, as make_ellipsoid() of
                            Analytic_surfaces.h), NAME.tensor: its exact Eq. 30 metric (the
                            shape operator, k_min and k_max exact; stretch sqrt(k_max/k_min)
                            in [1, A]; no clamp, no floor, no smoothing)
  subdivide IN.off OUT.off LEVELS
                            LEVELS midpoint subdivisions (1 to 4 triangles, new points on the
                            edges: the same surface, 4^LEVELS times the triangles)
  diagonal MESH.off FRACTION
                            prints FRACTION times the bounding-box diagonal of MESH.off
  identity MESH.off OUT.tensor
                            the identity tensor at every vertex (Euclidean quality of a
                            peer's output with benchmark_tools measure)
Tensor files are FORMATS.md section 1: m00 m01 m11 (planar) or m00 m01 m02 m11 m12 m22.
Root files (--metric root:PATH, read_metric_root_file()) have one root Q of M = Q^T Q a
line, row by row: q00 q01 q10 q11 (planar).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_planar_inputs import circular, grid, rect_grid, write_off, write_tensors  # noqa: E402


def fig4(out):
    v, t = grid(60, lambda i, j: True)
    write_off(os.path.join(out, "square60.off"), v, t)
    write_tensors(os.path.join(out, "fig4.tensor"), v,
                  lambda x, y: ((0.577 * (9.0 / 0.577) ** x) ** 2, 0.0, 1.0))


def square(out, nx, ny):
    v, t = rect_grid(nx, ny, 1.0, 1.0, lambda i, j: True)
    name = "square%dx%d" % (nx, ny)
    write_off(os.path.join(out, name + ".off"), v, t)
    write_tensors(os.path.join(out, name + "_circular.tensor"), v, circular)


# the holes of the plate, in cells of the 200 x 100 grid: (i0, i1, j0, j1), cells i0 <= i < i1
PLATE_HOLES = [(15, 35, 15, 35), (15, 35, 65, 85), (55, 75, 40, 60), (130, 140, 20, 30), (160, 170, 70, 80)]


def combined(x, y):
    """Fig. 7's combined field on the plate: rho(x) I on the left, rho = 100^(1 - d) with d
    the distance to (0.5, 0.5) over 0.5 (clamped; 100 at the centre, 1 from 0.5 away), and
    the circular field (Stretch 1 to 10) around (1.5, 0.5) on the right, blended linearly
    between x = 0.9 and x = 1.1."""
    d = min(1.0, math.hypot(x - 0.5, y - 0.5) / 0.5)
    rho = 100.0 ** (1.0 - d)
    m00, m01, m11 = circular(x - 1.0, y)
    w = min(1.0, max(0.0, (x - 0.9) / 0.2))
    return ((1.0 - w) * rho + w * m00, w * m01, (1.0 - w) * rho + w * m11)


def combined_root(x, y):
    """The root Q = S R of combined(x, y), designed as in Sec. 2.1: R the rotation whose rows
    are the radial and the tangent direction around (1.5, 0.5) (the frame of the circular
    field, singular at its centre, where R = I), S = diag(sqrt(a), sqrt(b)) with a and b the
    eigenvalues of the blend along those directions, so that Q^T Q = combined(x, y):
    a = (1 - w) rho + w Stretch^2, b = (1 - w) rho + w.  Returns q00, q01, q10, q11."""
    d = min(1.0, math.hypot(x - 0.5, y - 0.5) / 0.5)
    rho = 100.0 ** (1.0 - d)
    w = min(1.0, max(0.0, (x - 0.9) / 0.2))
    dx, dy = x - 1.5, y - 0.5
    r = math.hypot(dx, dy)
    stretch = 1.0 + 9.0 * r / math.sqrt(0.5)   # as circular(x - 1, y)
    c, s = (dx / r, dy / r) if r > 0.0 else (1.0, 0.0)
    sa = math.sqrt((1.0 - w) * rho + w * stretch * stretch)
    sb = math.sqrt((1.0 - w) * rho + w)
    return (sa * c, sa * s, -sb * s, sb * c)


def plate(out):
    def keep(i, j):
        return not any(i0 <= i < i1 and j0 <= j < j1 for i0, i1, j0, j1 in PLATE_HOLES)
    v, t = rect_grid(200, 100, 2.0, 1.0, keep)
    write_off(os.path.join(out, "plate.off"), v, t)
    write_tensors(os.path.join(out, "plate_combined.tensor"), v, combined)
    with open(os.path.join(out, "plate_combined.root"), "w") as f:
        f.write("# Fig. 7's combined field as a designed root Q = S R, one vertex a line: q00 q01 q10 q11\n")
        f.writelines("%.17g %.17g %.17g %.17g\n" % combined_root(x, y) for x, y in v)


def icosphere(level):
    phi = 0.5 * (1.0 + math.sqrt(5.0))
    coords = [(-1, phi, 0), (1, phi, 0), (-1, -phi, 0), (1, -phi, 0), (0, -1, phi), (0, 1, phi),
              (0, -1, -phi), (0, 1, -phi), (phi, 0, -1), (phi, 0, 1), (-phi, 0, -1), (-phi, 0, 1)]

    def normalized(p):
        n = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
        return (p[0] / n, p[1] / n, p[2] / n)
    pts = [normalized(c) for c in coords]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
            (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
            (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    oriented = []
    for a, b, c in tris:   # outward orientation
        pa, pb, pc = pts[a], pts[b], pts[c]
        u = [pb[k] - pa[k] for k in range(3)]
        w = [pc[k] - pa[k] for k in range(3)]
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        s = sum(n[k] * (pa[k] + pb[k] + pc[k]) for k in range(3))
        oriented.append((a, b, c) if s >= 0 else (a, c, b))
    tris = oriented
    for _ in range(level):
        mid = {}

        def midpoint(i, j):
            key = (min(i, j), max(i, j))
            if key not in mid:
                p, q = pts[i], pts[j]
                mid[key] = len(pts)
                pts.append(normalized((p[0] + q[0], p[1] + q[1], p[2] + q[2])))
            return mid[key]
        refined = []
        for a, b, c in tris:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            refined += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        tris = refined
    return pts, tris


def ellipsoid(out, a, level, name):
    """(a, 1, 1); the metric is the second fundamental form: M = P H P / |g| with
    g = (x/a^2, y, z), H = diag(1/a^2, 1, 1), P the tangent projector (both curvatures are
    positive: M = k_min d_min d_min^T + k_max d_max d_max^T, Eq. 30 with s_i^2 = k_i)."""
    pts, tris = icosphere(level)
    inv = (1.0 / (a * a), 1.0, 1.0)
    with open(os.path.join(out, name + ".off"), "w") as f, open(os.path.join(out, name + ".tensor"), "w") as g:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        g.write("# exact Eq. 30 metric of the ellipsoid (%g, 1, 1): m00 m01 m02 m11 m12 m22\n" % a)
        for p in pts:
            x = (a * p[0], p[1], p[2])
            f.write("%.17g %.17g %.17g\n" % x)
            grad = [x[k] * inv[k] for k in range(3)]
            norm = math.sqrt(sum(c * c for c in grad))
            n = [c / norm for c in grad]
            P = [[(1.0 if r == c else 0.0) - n[r] * n[c] for c in range(3)] for r in range(3)]
            # M = P diag(inv) P / norm
            M = [[sum(P[r][k] * inv[k] * P[k][c] for k in range(3)) / norm for c in range(3)] for r in range(3)]
            g.write("%.17g %.17g %.17g %.17g %.17g %.17g\n" % (M[0][0], M[0][1], M[0][2], M[1][1], M[1][2], M[2][2]))
        for t in tris:
            f.write("3 %d %d %d\n" % t)


def read_off(path):
    with open(path) as f:
        tokens = [t for line in f for t in (line.split("#")[0].split())]
    if tokens[0] != "OFF":
        sys.exit("paper_inputs.py: %s: not a text OFF file" % path)
    nv, nf = int(tokens[1]), int(tokens[2])
    k = 4
    pts = []
    for _ in range(nv):
        pts.append((float(tokens[k]), float(tokens[k + 1]), float(tokens[k + 2])))
        k += 3
    tris = []
    for _ in range(nf):
        m = int(tokens[k])
        poly = [int(tokens[k + 1 + i]) for i in range(m)]
        k += 1 + m
        for i in range(1, m - 1):   # fan
            tris.append((poly[0], poly[i], poly[i + 1]))
    return pts, tris


def subdivide(src, dst, levels):
    pts, tris = read_off(src)
    for _ in range(levels):
        mid = {}

        def midpoint(i, j):
            key = (i, j) if i < j else (j, i)
            r = mid.get(key)
            if r is None:
                p, q = pts[i], pts[j]
                r = mid[key] = len(pts)
                pts.append(((p[0] + q[0]) * 0.5, (p[1] + q[1]) * 0.5, (p[2] + q[2]) * 0.5))
            return r
        refined = []
        for a, b, c in tris:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            refined += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        tris = refined
    with open(dst, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
        f.writelines("%.17g %.17g %.17g\n" % p for p in pts)
        f.writelines("3 %d %d %d\n" % t for t in tris)


def diagonal(mesh, fraction):
    pts, _ = read_off(mesh)
    d = sum((max(p[k] for p in pts) - min(p[k] for p in pts)) ** 2 for k in range(3)) ** 0.5
    print("%.6g" % (fraction * d))


def identity(mesh, dst):
    with open(mesh) as f:
        f.readline()
        nv = int(f.readline().split()[0])
    with open(dst, "w") as g:
        g.writelines("1 0 0 1 0 1\n" for _ in range(nv))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    kind, args = sys.argv[1], sys.argv[2:]
    if kind in ("fig4", "square", "plate", "ellipsoid"):
        os.makedirs(args[0], exist_ok=True)
    if kind == "fig4":
        fig4(args[0])
    elif kind == "square":
        square(args[0], int(args[1]), int(args[2]))
    elif kind == "plate":
        plate(args[0])
    elif kind == "ellipsoid":
        ellipsoid(args[0], float(args[1]), int(args[2]), args[3])
    elif kind == "subdivide":
        subdivide(args[0], args[1], int(args[2]))
    elif kind == "diagonal":
        diagonal(args[0], float(args[1]))
    elif kind == "identity":
        identity(args[0], args[1])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
