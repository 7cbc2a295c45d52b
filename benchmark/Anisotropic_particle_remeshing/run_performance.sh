#!/usr/bin/env bash
# Runs the optimizer benchmark cases of the README, one process per case, and prints
# one line per case.  Usage: benchmark/Anisotropic_particle_remeshing/run_performance.sh [BUILD_DIR]
# (case 8 runs the program, BUILD_DIR/examples/Anisotropic_particle_remeshing/anisotropic_remesh;
# APR_CASES="8" runs only the listed cases; case 9, 1,000,000 particles on 4,147,200
# triangles, about 6 minutes and 2.3 GB, runs only when listed: APR_CASES=9; case 8 ends
# with the s = 1000 square as 160 x 160 / 40 / 10 grids: the flat input faces far finer
# than a cell across the cells are merged before the refinement, so the extraction time
# follows the number of cells, not the input's resolution nor the stretch; with
# APR_BASELINE=OTHER_PROGRAM, case 8 then times OTHER_PROGRAM and this build's program in
# turn, A B A B, 5 pairs (APR_PAIRS), at s = 1000, and prints the median ratio of
# timing.extraction)
set -euo pipefail
build="${1:-build}"
bin="$build/benchmark/Anisotropic_particle_remeshing/optimizer_benchmark"
prog="$build/examples/Anisotropic_particle_remeshing/anisotropic_remesh"
cases="${APR_CASES:-1 2 3 4 5 6 7 8}"
want() { case " $cases " in *" $1 "*) return 0;; *) return 1;; esac; }
if [ "$cases" != "8" ]; then   # every case but 8 runs the benchmark program
  [ -x "$bin" ] || { echo "build it first: cmake --build $build --target optimizer_benchmark" >&2; exit 1; }
fi
if want 1; then
echo "# 1. Dupin cyclide 360x360 (129,600 vertices), curvature metric, 8,000 particles, 50 iterations"
"$bin" --surface cyclide --grid 360 --vertices 8000 --iterations 50 --extract
fi
if want 2; then
echo "# 2. cost per iteration against n (cyclide 360x360, 20 iterations)"
for n in 2000 8000 32000 128000; do
  "$bin" --surface cyclide --grid 360 --vertices "$n" --iterations 20
done
fi
if want 3; then
echo "# 3. memory: 128,000 particles on a 1,036,800-triangle cyclide (720x720), 20 iterations"
"$bin" --surface cyclide --grid 720 --vertices 128000 --iterations 20
fi
if want 4; then
echo "# 4. ellipsoid (10,1,1), level 6 (40,962 vertices), 8,000 particles, 50 iterations, with extraction"
"$bin" --surface ellipsoid --level 6 --vertices 8000 --iterations 50 --extract
fi
if want 5; then
echo "# 5. the 6D mode (Sec. 4.4): cyclide 360x360, S = 0.15 (3 % of the diagonal), 8,000 particles, 50 iterations, with extraction"
"$bin" --surface cyclide --grid 360 --vertices 8000 --iterations 50 --extract --six-d 0.15
fi
if want 6; then
echo "# 6. the 6D mode at the scale of the paper's Sec. 5.3: 50,000 particles on the 1,036,800-triangle cyclide, 100 iterations"
"$bin" --surface cyclide --grid 720 --vertices 50000 --iterations 100 --extract --six-d 0.15
fi
if want 7; then
echo "# 7. extraction against input size: 8,000 particles, curvature metric, 50 iterations, on the cyclide at 64,800 / 259,200 / 1,036,800 triangles"
for g in 180 360 720; do
  "$bin" --surface cyclide --grid "$g" --vertices 8000 --iterations 50 --extract
done
fi
if want 8; then
  echo "# 8. extraction under stretch (the paper's Fig. 5 case at s = 1000): the unit square as a 160 x 160 grid (make_planar_inputs.py), uniform metric diag(s^2, 1), 2,000 vertices, the program with --no-features (the paper's method) and with its default (features); timing.extraction and its split from the report"
  [ -x "$prog" ] || { echo "build it first: cmake --build $build --target anisotropic_remesh" >&2; exit 1; }
  dir="$(mktemp -d)"
  python3 "$(dirname "${BASH_SOURCE[0]}")/make_planar_inputs.py" "$dir" >/dev/null
  for s in 10 100 1000; do
    awk -v s="$s" '{ print s * s, 0, 1 }' "$dir/square_fig5.tensor" > "$dir/square_s$s.tensor"
    for f in --no-features --features; do
      "$prog" "$dir/square.off" -n 2000 --metric "file:$dir/square_s$s.tensor" -o "$dir/out.off" --report "$dir/r.json" --quiet "$f" \
        || { echo "stretch $s $f: exit $?"; continue; }
      python3 - "$s" "$f" "$dir/r.json" <<'EOF'
import json, sys
s, f, r = sys.argv[1:4]
j = json.load(open(r)); e = j["extraction"]; t = j["timing"]; q = j["quality"]
print("stretch %4s %-13s extraction %6.3f s (refinement %.3f, labelling %.3f, dual %.3f, post-pass %.3f) | "
      "%7d refined faces | optimization %.3f s | %d vertices, G_avg %.4f, theta_min %.2f"
      % (s, f, t["extraction"], t["extraction_refinement"], t["extraction_labelling"], t["extraction_dual"],
         t["extraction_post_pass"], e["refined_faces"], t["optimization"], j["output"]["vertices"],
         q["G_avg"], q["theta_min_deg"]))
EOF
    done
  done
  echo "# 8 (grids). the same square and metric at s = 1000 (uniform:1000000,0,1) as 160 x 160 / 40 / 10 grids: faces 0.006 / 0.025 / 0.1 wide in the metric where a cell is about 0.7, 6.25 long"
  python3 - "$dir" <<'EOF'
import sys
d = sys.argv[1]
for ny in (160, 40, 10):
    nx, idx, verts, tris = 160, {}, [], []
    for j in range(ny):
        for i in range(nx):
            cs = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            for c in cs:
                if c not in idx:
                    idx[c] = len(verts)
                    verts.append((c[0] / nx, c[1] / ny))
            a, b, c, e = (idx[x] for x in cs)
            tris += [(a, b, c), (a, c, e)] if (i + j) % 2 == 0 else [(a, b, e), (b, c, e)]
    with open("%s/grid160x%d.off" % (d, ny), "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(tris)))
        for x, y in verts:
            f.write("%.17g %.17g 0\n" % (x, y))
        for t in tris:
            f.write("3 %d %d %d\n" % t)
EOF
  for ny in 160 40 10; do
    for f in --no-features --features; do
      "$prog" "$dir/grid160x$ny.off" -n 2000 --metric uniform:1000000,0,1 -o "$dir/out.off" --report "$dir/r.json" --quiet "$f" \
        || { echo "grid 160x$ny $f: exit $?"; continue; }
      python3 - "160x$ny" "$f" "$dir/r.json" <<'EOF'
import json, sys
g, f, r = sys.argv[1:4]
j = json.load(open(r)); e = j["extraction"]; t = j["timing"]; q = j["quality"]
print("grid %-7s %-13s extraction %6.3f s (refinement %.3f, labelling %.3f, dual %.3f, post-pass %.3f) | "
      "%7d refined faces | %d vertices, G_avg %.4f, theta_min %.2f"
      % (g, f, t["extraction"], t["extraction_refinement"], t["extraction_labelling"], t["extraction_dual"],
         t["extraction_post_pass"], e["refined_faces"], j["output"]["vertices"], q["G_avg"], q["theta_min_deg"]))
EOF
    done
  done
  if [ -n "${APR_BASELINE:-}" ]; then
    echo "# 8 (A/B). timing.extraction of $APR_BASELINE (A) and $prog (B) in turn, s = 1000, 160 x 160 grid, ${APR_PAIRS:-5} pairs"
    for f in --no-features --features; do
      ta=""; tb=""
      for i in $(seq "${APR_PAIRS:-5}"); do
        for p in "$APR_BASELINE" "$prog"; do
          "$p" "$dir/square.off" -n 2000 --metric "file:$dir/square_s1000.tensor" -o "$dir/out.off" --report "$dir/r.json" --quiet "$f" \
            || { echo "A/B $p $f: exit $?"; continue; }
          x="$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["timing"]["extraction"])' "$dir/r.json")"
          if [ "$p" = "$prog" ]; then tb="$tb $x"; else ta="$ta $x"; fi
        done
      done
      python3 - "$f" "$ta" "$tb" <<'EOF'
import statistics, sys
f, a, b = sys.argv[1], [float(x) for x in sys.argv[2].split()], [float(x) for x in sys.argv[3].split()]
print("A/B %-13s A %s | B %s | median A %.3f s, B %.3f s, median ratio A/B %.2f"
      % (f, " ".join("%.3f" % x for x in a), " ".join("%.3f" % x for x in b), statistics.median(a),
         statistics.median(b), statistics.median([x / y for x, y in zip(a, b)])))
EOF
    done
  fi
  rm -rf "$dir"
fi
if want 9; then
  echo "# 9. scale (issue 12): the cyclide 1440x1440 (4,147,200 triangles), exact curvature metric, 8,000 / 32,000 / 128,000 / 512,000 / 1,000,000 particles, 8 iterations; the AABB tree built before the timed run (tree_s); steady_ms_per_iteration: the mean of iterations 2-8"
  for n in 8000 32000 128000 512000 1000000; do
    "$bin" --surface cyclide --grid 1440 --vertices "$n" --iterations 8 --prebuild-tree --iteration-times
  done
fi
