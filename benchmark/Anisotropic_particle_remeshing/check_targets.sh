#!/usr/bin/env bash
# Checks the mesh-generation targets of the README (issue "Mesh generation", item 5) on
# the analytic inputs and prints one line per figure: the target, the measured value and
# PASS or FAIL; exits 1 if any figure misses its target.
#
#   benchmark/Anisotropic_particle_remeshing/check_targets.sh [BUILD_DIR] [RUNS]
#
# Quality figures are deterministic (fixed seed).  Times vary from run to run on a shared
# machine: each case runs RUNS times (default 3) and its times are the fastest run's, as
# the timings of the README are.  "total" counts initialization, optimization and
# extraction (with its post-pass), as the paper's timings do; the Hausdorff distance is
# a measure, timed apart.
set -euo pipefail
build="${1:-build}"
runs="${2:-3}"
bin="$build/benchmark/Anisotropic_particle_remeshing/optimizer_benchmark"
[ -x "$bin" ] || { echo "build it first: cmake --build $build --target optimizer_benchmark" >&2; exit 1; }

# best CASE_NAME ARGS...: runs the case RUNS times, prints the line of the fastest run
best() {
  local line out bestline="" besttime=""
  for _ in $(seq "$runs"); do
    out="$("$bin" "$@")"
    line="$(printf '%s\n' "$out" | tail -1)"
    t="$(printf '%s\n' "$line" | tr ' ' '\n' | sed -n 's/^total_s=//p')"
    if [ -z "$besttime" ] || python3 -c "import sys; sys.exit(0 if $t < $besttime else 1)"; then
      besttime="$t"; bestline="$line"
    fi
  done
  printf '%s\n' "$bestline"
}

# check LINE "key op value" ...: one output line per condition
failures=0
check() {
  local line="$1"; shift
  python3 - "$line" "$@" <<'EOF' || failures=$((failures + 1))
import sys
kv = dict(f.split("=", 1) for f in sys.argv[1].split() if "=" in f)
bad = 0
for cond in sys.argv[2:]:
    key, op, ref = cond.split()
    got = float(kv[key])
    ok = {"<=": got <= float(ref), ">=": got >= float(ref), "==": got == float(ref)}[op]
    print("  %-6s %-14s %s %-8s measured %s" % ("PASS" if ok else "FAIL", key, op, ref, kv[key]))
    bad += not ok
sys.exit(1 if bad else 0)
EOF
}

echo "# Dupin cyclide, 129,600 vertices (360 x 360), exact curvature metric, 8,000 vertices, 50 iterations:"
echo "# at least every figure of Zhong et al. 2014 (100 iterations), in at most 2 s, extraction at most 0.5 s"
line="$(best --surface cyclide --grid 360 --vertices 8000 --iterations 50 --extract)"
echo "$line"
check "$line" "valid == 1" "output_vertices == 8000" "G_min >= 0.3771" "G_avg >= 0.9068" \
      "theta_min >= 22.57" "theta_avg >= 52.48" "pct_below_30 <= 0.0187" "total_s <= 2" "extract_s <= 0.5"

echo "# ellipsoid (10,1,1), level-6 icosphere (40,962 vertices), exact curvature metric, 8,000 vertices, 50 iterations:"
echo "# G_avg >= 0.93, theta_min >= 35, 0 % below 30 degrees, G_area std <= 0.06, exactly 8,000 vertices, at most 1 s"
line="$(best --surface ellipsoid --level 6 --vertices 8000 --iterations 50 --extract --hausdorff)"
echo "$line"
check "$line" "valid == 1" "output_vertices == 8000" "G_avg >= 0.93" "theta_min >= 35" "pct_below_30 == 0" \
      "G_area_std <= 0.06" "total_s <= 1"

echo "# unit sphere, level-6 icosphere, isotropic metric, 2,000 vertices, 50 iterations:"
echo "# G_avg >= 0.90 and no angle below 25 degrees"
line="$(best --surface sphere --level 6 --vertices 2000 --iterations 50 --extract --hausdorff)"
echo "$line"
check "$line" "valid == 1" "output_vertices == 2000" "G_avg >= 0.90" "theta_min >= 25"

if [ "$failures" -eq 0 ]; then echo "all targets met"; else echo "$failures case(s) missed a target"; exit 1; fi
