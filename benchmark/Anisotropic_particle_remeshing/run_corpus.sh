#!/usr/bin/env bash
# Regression runs on the test corpus (CGAL testsuite style, through the program):
# real meshes of CGAL's data set (Debian's libcgal-demo, data/meshes/) and the
# built-in ellipsoid, each with isotropic, curvature and a user-designed anisotropic
# metric at two vertex counts.  Every run must produce a valid 2-manifold with the
# input's components, genus and boundary loops (the report's topology block), with
# exactly the requested vertex count unless topology control inserted particles, and
# quality above floors written next to each case.
# Usage: run_corpus.sh PROGRAM [DATA_TARBALL]
# Not yet part of CTest: on this version several real meshes fail (see the issue notes).
set -u
prog="$(readlink -f "$1")"
tarball="${2:-/usr/share/doc/libcgal-dev/data.tar.gz}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
if [ ! -r "$tarball" ]; then
  echo "CGAL's data set ($tarball, Debian package libcgal-demo) is missing: scripts/setup.sh installs it"
  exit 1
fi
meshes="bunny00 elephant fandisk knot2 camel dino man blade"
members=""
for m in $meshes; do members="$members data/meshes/$m.off"; done
tar xzf "$tarball" $members || exit 1

pass=0
fail=0
# run NAME VERTICES METRIC MIN_G_AVG MIN_THETA_MIN [INPUT]
run() {
  local name="$1" n="$2" metric="$3" gavg="$4" tmin="$5" input="${6:-}"
  local out="$work/out.off" rep="$work/report.json"
  rm -f "$out" "$rep"
  if ! "$prog" $input -n "$n" --metric "$metric" --iterations 60 -o "$out" --report "$rep" --quiet 2> err.txt; then
    fail=$((fail + 1)); echo "FAILED: $name n=$n $metric: exit $?: $(cat err.txt)"; return
  fi
  if python3 - "$rep" "$n" "$gavg" "$tmin" > check.txt 2>&1 <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
n, gavg, tmin = int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
t, q, x = r["topology"], r["quality"], r["extraction"]
assert t["manifold"] and t["matches_input"], t
assert r["output"]["vertices"] == n + x["inserted_particles"], (r["output"], x)
assert q["G_avg"] >= gavg, ("G_avg", q["G_avg"], gavg)
assert q["theta_min_deg"] >= tmin, ("theta_min", q["theta_min_deg"], tmin)
print("G_min %.3f G_avg %.3f theta_min %.1f <30 %.3f%% inserted %d hausdorff %.4f%%" % (
      q["G_min"], q["G_avg"], q["theta_min_deg"], q["percent_min_angle_below_30"],
      x["inserted_particles"], r["hausdorff_percent_bbox_diagonal"]))
EOF
  then
    pass=$((pass + 1)); echo "ok: $name n=$n $metric: $(cat check.txt)"
  else
    fail=$((fail + 1)); echo "FAILED: $name n=$n $metric: $(cat check.txt)"
  fi
}

# the built-in ellipsoid (10,1,1) with its exact curvature metric
run ellipsoid 2000 curvature 0.90 25
for m in $meshes; do
  for n in 1000 4000; do
    run "$m" "$n" isotropic 0.85 15 "data/meshes/$m.off"
    run "$m" "$n" "curvature:max_stretch=4" 0.80 10 "data/meshes/$m.off"
    run "$m" "$n" "uniform:4,0,0,1,0,1" 0.80 10 "data/meshes/$m.off"
  done
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
