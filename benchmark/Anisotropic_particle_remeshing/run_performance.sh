#!/usr/bin/env bash
# Runs the optimizer benchmark cases of the README, one process per case, and prints
# one line per case.  Usage: benchmark/Anisotropic_particle_remeshing/run_performance.sh [BUILD_DIR]
set -euo pipefail
build="${1:-build}"
bin="$build/benchmark/Anisotropic_particle_remeshing/optimizer_benchmark"
[ -x "$bin" ] || { echo "build it first: cmake --build $build --target optimizer_benchmark" >&2; exit 1; }
echo "# 1. Dupin cyclide 360x360 (129,600 vertices), curvature metric, 8,000 particles, 50 iterations"
"$bin" --surface cyclide --grid 360 --vertices 8000 --iterations 50 --extract
echo "# 2. cost per iteration against n (cyclide 360x360, 20 iterations)"
for n in 2000 8000 32000 128000; do
  "$bin" --surface cyclide --grid 360 --vertices "$n" --iterations 20
done
echo "# 3. memory: 128,000 particles on a 1,036,800-triangle cyclide (720x720), 20 iterations"
"$bin" --surface cyclide --grid 720 --vertices 128000 --iterations 20
echo "# 4. ellipsoid (10,1,1), level 6 (40,962 vertices), 8,000 particles, 50 iterations, with extraction"
"$bin" --surface ellipsoid --level 6 --vertices 8000 --iterations 50 --extract
echo "# 5. the 6D mode (Sec. 4.4): cyclide 360x360, S = 0.15 (3 % of the diagonal), 8,000 particles, 50 iterations, with extraction"
"$bin" --surface cyclide --grid 360 --vertices 8000 --iterations 50 --extract --six-d 0.15
echo "# 6. the 6D mode at the scale of the paper's Sec. 5.3: 50,000 particles on the 1,036,800-triangle cyclide, 100 iterations"
"$bin" --surface cyclide --grid 720 --vertices 50000 --iterations 100 --extract --six-d 0.15
echo "# 7. extraction against input size: 8,000 particles, curvature metric, 50 iterations, on the cyclide at 64,800 / 259,200 / 1,036,800 triangles"
for g in 180 360 720; do
  "$bin" --surface cyclide --grid "$g" --vertices 8000 --iterations 50 --extract
done
