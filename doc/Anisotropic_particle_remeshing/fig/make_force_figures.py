#!/usr/bin/env python3
# Regenerates fig/force_eq21.svg, force_eq24.svg and force_eq25.svg
# of the user manual (the comparison of the three force policies of Sec. 3.3 / Fig. 4).
#
#   python3 make_force_figures.py PATH/TO/anisotropic_remesh [OUTPUT_DIR]
#
# Input: the unit square as a 60 x 60 grid (7,200 triangles, z = 0) with the per-vertex
# planar metric diag(Stretch(x)^2, 1), Stretch(x) = 0.577 (9 / 0.577)^x, the range
# [0.577, 9] of the paper's Fig. 4; 340 particles, seed 1, default settings otherwise.
import os
import subprocess
import sys

program = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))
N = 60
points = [(i / N, j / N) for i in range(N + 1) for j in range(N + 1)]
index = lambda i, j: i * (N + 1) + j
triangles = []
for i in range(N):
    for j in range(N):
        a, b, c, d = index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)
        triangles += [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
with open("square.off", "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(points), len(triangles)))
    f.writelines("%.17g %.17g 0\n" % p for p in points)
    f.writelines("3 %d %d %d\n" % t for t in triangles)
with open("stretch_metric.txt", "w") as f:
    f.write("# planar metric diag(Stretch(x)^2, 1), Stretch(x) = 0.577 (9/0.577)^x\n")
    for x, _ in points:
        s = 0.577 * (9.0 / 0.577) ** x
        f.write("%.17g 0 1\n" % (s * s))
for force in ("eq21", "eq24", "eq25"):
    command = [program, "square.off", "--metric", "file:stretch_metric.txt", "-n", "340",
               "--force", force, "--seed", "1", "-o", "square_%s.off" % force,
               "--svg", os.path.join(out, "force_%s.svg" % force), "--report", "report_%s.json" % force,
               "--quiet"]
    subprocess.run(command, check=True)
