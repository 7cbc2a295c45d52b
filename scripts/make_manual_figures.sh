#!/usr/bin/env bash
# Regenerates the manual's pictures of remeshed surfaces, written by the program's
# `--svg` (an orthographic view in the default direction, the one of the 26 axis and
# diagonal directions that shows the most front-facing area; back faces culled, flat
# shading times the color of G; the elephant from the front), into
# doc/Anisotropic_particle_remeshing/fig/:
#
#   surface_ellipsoid.svg   the built-in ellipsoid (10, 1, 1), its exact curvature metric
#   surface_cyclide.svg     the Dupin cyclide (1, 0.95, 0.66), 180 x 180, made here, under
#                           the curvature metric the program estimates (stretch clamped to 10)
#   surface_elephant.svg    CGAL's elephant.off under a designed metric (written here):
#                           stretch 4 along a direction turning a full turn along the
#                           longest axis of the bounding box, as benchmark_tools write-metric;
#                           seen from the front (--view 0,0,1: the model's up is +y)
#   surface_fandisk.svg     CGAL's fandisk.off, --features --sharp-angle 60
#
#   bash scripts/make_manual_figures.sh [PROGRAM]
#
# PROGRAM defaults to build/examples/Anisotropic_particle_remeshing/anisotropic_remesh
# (build it with `cmake --build build --target anisotropic_remesh`).  CGAL's data set is
# read from $APR_DATA (default /tmp/data/data/meshes), extracted there from Debian's
# /usr/share/doc/libcgal-dev/data.tar.gz when missing.  Needs python3 (the cyclide and
# the designed metric).  Every run has --seed 0, so the pictures are the same on every
# machine and for every --threads (THREADS, default 2).  Prints each run's summary and
# each picture's size.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PROG="$(readlink -f "${1:-$ROOT/build/examples/Anisotropic_particle_remeshing/anisotropic_remesh}")"
FIG="$ROOT/doc/Anisotropic_particle_remeshing/fig"
DATA="${APR_DATA:-/tmp/data/data/meshes}"
THREADS="${THREADS:-2}"
[ -x "$PROG" ] || { echo "make_manual_figures.sh: no program '$PROG' (build the anisotropic_remesh target)" >&2; exit 2; }
command -v python3 > /dev/null || { echo "make_manual_figures.sh: python3 is needed" >&2; exit 2; }
if [ ! -f "$DATA/fandisk.off" ] && [ -z "${APR_DATA:-}" ]; then
  mkdir -p /tmp/data && tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C /tmp/data
fi
for f in elephant.off fandisk.off; do
  [ -f "$DATA/$f" ] || { echo "make_manual_figures.sh: no '$DATA/$f' (set APR_DATA)" >&2; exit 2; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The Dupin cyclide of make_dupin_cyclide() (Analytic_surfaces.h): (a, b, mu) = (1, 0.95,
# 0.66), u_i = 2 pi i / n, v_j = 2 pi (j + 1/2) / n, triangles with X_u x X_v outwards.
python3 - "$work/cyclide_180.off" 180 <<'EOF'
import math, sys
path, n = sys.argv[1], int(sys.argv[2])
a, b, mu = 1.0, 0.95, 0.66
c = math.sqrt(a * a - b * b)
delta = 0.0 if n % 4 == 2 else 0.5
with open(path, 'w') as out:
    out.write('OFF\n%d %d 0\n' % (n * n, 2 * n * n))
    for i in range(n):
        for j in range(n):
            u, v = 2 * math.pi * i / n, 2 * math.pi * (j + delta) / n
            D = a - c * math.cos(u) * math.cos(v)
            out.write('%.17g %.17g %.17g\n' % ((mu * (c - a * math.cos(u) * math.cos(v)) + b * b * math.cos(u)) / D,
                                               b * math.sin(u) * (a - mu * math.cos(v)) / D,
                                               b * math.sin(v) * (c * math.cos(u) - mu) / D))
    for i in range(n):
        for j in range(n):
            p, q = i * n + j, ((i + 1) % n) * n + j
            pv, qv = i * n + (j + 1) % n, ((i + 1) % n) * n + (j + 1) % n
            out.write('3 %d %d %d\n3 %d %d %d\n' % (p, q, qv, p, qv, pv))
EOF

# A designed metric for an OFF file, one tensor per vertex of the file: stretch S along
# d(t) = (cos 2 pi t, sin 2 pi t) in the two other axes, t the position along the longest
# axis of the bounding box, isotropic across, in units of the diagonal.
python3 - "$DATA/elephant.off" "$work/elephant_metric.txt" 4 <<'EOF'
import math, sys
t = open(sys.argv[1]).read().split()
nv = int(t[1])
P = [tuple(map(float, t[4 + 3 * i:7 + 3 * i])) for i in range(nv)]
S = float(sys.argv[3])
lo = [min(p[k] for p in P) for k in range(3)]; hi = [max(p[k] for p in P) for k in range(3)]
ext = [hi[k] - lo[k] for k in range(3)]
axis = ext.index(max(ext))
base = 1.0 / sum(e * e for e in ext)
with open(sys.argv[2], 'w') as out:
    out.write('# m00 m01 m02 m11 m12 m22, one line per vertex\n')
    for p in P:
        angle = 2 * math.pi * (p[axis] - lo[axis]) / ext[axis]
        d = [0.0, 0.0, 0.0]
        d[(axis + 1) % 3], d[(axis + 2) % 3] = math.cos(angle), math.sin(angle)
        M = [[base * ((1.0 if r == s else 0.0) + (S * S - 1) * d[r] * d[s]) for s in range(3)] for r in range(3)]
        out.write('%r %r %r %r %r %r\n' % (M[0][0], M[0][1], M[0][2], M[1][1], M[1][2], M[2][2]))
EOF

# figure NAME ARGS...: one run of the program, its picture into fig/surface_NAME.svg
figure() {
  local name="$1"; shift
  local start; start=$(date +%s.%N)
  (cd "$work" && "$PROG" "$@" --seed 0 --threads "$THREADS" -o "$name.off" --report "$name.json" \
                         --svg "$name.svg")
  cp "$work/$name.svg" "$FIG/surface_$name.svg"
  echo "surface_$name.svg: $(wc -c < "$FIG/surface_$name.svg") bytes, $(grep -c '<polygon' "$FIG/surface_$name.svg") triangles drawn, $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"
}

figure ellipsoid -n 3000
figure cyclide cyclide_180.off -n 3000 --metric curvature
figure elephant "$DATA/elephant.off" -n 3000 --metric file:elephant_metric.txt --view 0,0,1
figure fandisk "$DATA/fandisk.off" -n 3000 --features --sharp-angle 60
