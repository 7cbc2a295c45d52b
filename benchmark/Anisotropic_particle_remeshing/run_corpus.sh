#!/usr/bin/env bash
# Regression runs on the test corpus (CGAL testsuite style, through the program): real
# meshes of CGAL's data set (Debian's libcgal-demo, data/meshes/) and the built-in
# ellipsoid, with isotropic, curvature and a user-designed anisotropic metric and the 6D
# embedding at two vertex counts.  (The analytic corpus -- sphere, torus, open cylinder, planar square
# and annulus, ellipsoid, Dupin cyclides -- is in test_dual.cpp.)
#
# Every run must produce a valid 2-manifold with the input's components, genus and
# boundary loops (the report's topology block), with exactly the requested vertex count
# plus the particles that topology control inserted (reported), and quality at least
# the floors of its line: G_avg and theta_min pinned below what this version measured by
# one rule for every case, G_avg - 0.015 and 80 % of theta_min (the runs are deterministic
# for a given seed; the line of the sphere at 2,000 vertices holds the issue's target), so
# that a regression fails.  The floors differ from case to case: meshes with sharp
# features and thin parts below the particle spacing (fandisk, blade, camel, dino) do
# not reach the quality of smooth ones yet (see the README's limitations).
#
# Inputs that self-intersect (man: 848 pairs of faces, where hands and arms go through
# the body) cannot be remeshed with their topology and orientation: those lines expect
# exit code 4 with one line on stderr that says so, and no output file ("exit4"); so
# must the 6D run on camel at 4,000 vertices, at the hairpin folds of its mouth
# ("exit4-fold", see the README's limitations).
#
# Usage: run_corpus.sh PROGRAM [DATA_TARBALL] (CTest `corpus_regression`)
set -u
prog="$(readlink -f "$1")"
shift
tarball="${1:-/usr/share/doc/libcgal-dev/data.tar.gz}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
if [ ! -r "$tarball" ]; then
  echo "CGAL's data set ($tarball, Debian package libcgal-demo) is missing: scripts/setup.sh installs it"
  exit 1
fi
meshes="sphere bunny00 elephant fandisk knot2 camel dino man blade double-torus-example
        horizons elephant-with-holes armadillo mech-holes-shark triceratops rotor_small blobby_3cc femur plane
        pinion"
members=""
for m in $meshes; do members="$members data/meshes/$m.off"; done
tar xzf "$tarball" $members || exit 1

pass=0
fail=0
# run NAME VERTICES METRIC MIN_G_AVG MIN_THETA_MIN [INPUT] [OPTIONS]
# with OPTIONS (features), the report must also show feature curves and every input
# corner as an output vertex (max corner distance 0)
run() {
  local name="$1" n="$2" metric="$3" gavg="$4" tmin="$5" input="${6:-}" options="${7:-}" features=1
  [ "$options" = "--no-features" ] && features=""
  local out="$work/out.off" rep="$work/report.json" rc=0
  rm -f "$out" "$rep"
  "$prog" $input -n "$n" --metric "$metric" --iterations 60 $options -o "$out" --report "$rep" --quiet 2> err.txt || rc=$?
  if [ "$rc" -ne 0 ]; then
    fail=$((fail + 1)); echo "FAILED: $name n=$n $metric $options: exit $rc: $(cat err.txt)"; return
  fi
  if python3 - "$rep" "$n" "$gavg" "$tmin" "$features" > check.txt 2>&1 <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
n, gavg, tmin, with_features = int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5] == "1"
t, q, x, f = r["topology"], r["quality"], r["extraction"], r["features"]
assert t["manifold"] and t["matches_input"], t
assert r["output"]["vertices"] == n + x["inserted_particles"], (r["output"], x)
assert q["G_avg"] >= gavg, ("G_avg", q["G_avg"], gavg)
assert q["theta_min_deg"] >= tmin, ("theta_min", q["theta_min_deg"], tmin)
line = "G_min %.3f G_avg %.3f theta_min %.1f <30 %.3f%% inserted %d hausdorff %.4f%%" % (
       q["G_min"], q["G_avg"], q["theta_min_deg"], q["percent_min_angle_below_30"],
       x["inserted_particles"], r["hausdorff_percent_bbox_diagonal"])
if with_features:
    c = f["conformity"]
    assert f["enabled"] and f["curves"] > 0 and c["max_corner_distance_percent"] < 1e-7, ("features", f)
    line += " curves %d corners %d feature max %.4f%%" % (f["curves"], f["corners"], c["max_feature_distance_percent"])
print(line)
EOF
  then
    pass=$((pass + 1)); echo "ok: $name n=$n $metric $options: $(cat check.txt)"
  else
    fail=$((fail + 1)); echo "FAILED: $name n=$n $metric $options: $(tail -1 check.txt)"
  fi
}

# rejects NAME VERTICES METRIC INPUT NOTE WHAT: exit 4, one line on stderr with the note
# NOTE (a regular expression) that names the input's defect WHAT, no output file
rejects() {
  local name="$1" n="$2" metric="$3" input="$4" note="$5" what="$6" rc=0
  rm -f "$work/out.off" "$work/report.json"
  "$prog" $input -n "$n" --metric "$metric" --iterations 60 --no-features -o "$work/out.off" \
    --report "$work/report.json" --quiet 2> err.txt || rc=$?
  if [ "$rc" -eq 4 ] && [ "$(wc -l < err.txt)" -eq 1 ] && grep -q "$note" err.txt \
     && [ ! -e "$work/out.off" ] && [ ! -e "$work/report.json" ]; then
    pass=$((pass + 1)); echo "ok: $name n=$n $metric: rejected (exit 4, $what named)"
  else
    fail=$((fail + 1)); echo "FAILED: $name n=$n $metric: expected exit 4 naming the $what, got exit $rc: $(cat err.txt)"
  fi
}

# name vertices metric min_G_avg min_theta_min [exit4 | exit4-fold | features | sharp:DEG]
# (features: the borders are feature curves, --sharp-angle 180; sharp:DEG: borders and the
# edges above DEG, --sharp-angle DEG; otherwise --no-features, the paper's method)
while read -r name n metric gavg tmin known; do
  [ -z "$name" ] || [ "${name#\#}" != "$name" ] && continue
  options="--no-features"   # the paper's method unless the line asks for features
  case "$known" in
    features) options="--features --sharp-angle 180" ;;   # the borders only
    sharp:*) options="--sharp-angle ${known#sharp:}" ;;
  esac
  input=""
  [ "$name" = ellipsoid ] || input="data/meshes/$name.off"
  if [ "$known" = exit4 ]; then
    rejects "$name" "$n" "$metric" "$input" "note: the input self-intersects ([0-9]* pairs\{0,1\} of faces" "self-intersections"
    continue
  fi
  if [ "$known" = exit4-fold ]; then
    rejects "$name" "$n" "$metric" "$input" "near (.*note: there the surface comes back facing the other way" "fold"
    continue
  fi
  run "$name" "$n" "$metric" "$gavg" "$tmin" "$input" "$options"
done <<'CASES'
ellipsoid 2000 curvature 0.92 31.1
# the issue's sphere target: isotropic, 2,000 vertices, G_avg >= 0.90, no angle below 25
sphere 2000 isotropic 0.90 25
bunny00 1000 isotropic 0.86 18.5
bunny00 1000 curvature:max_stretch=4 0.81 16.0
bunny00 1000 uniform:4,0,0,1,0,1 0.85 15.4
bunny00 4000 isotropic 0.88 22.8
bunny00 4000 curvature:max_stretch=4 0.86 15.8
bunny00 4000 uniform:4,0,0,1,0,1 0.88 14.3
elephant 1000 isotropic 0.84 20.6
elephant 1000 curvature:max_stretch=4 0.82 16.6
elephant 1000 uniform:4,0,0,1,0,1 0.82 11.7
elephant 4000 isotropic 0.88 23.8
elephant 4000 curvature:max_stretch=4 0.86 13.9
elephant 4000 uniform:4,0,0,1,0,1 0.86 18.1
fandisk 1000 isotropic 0.86 22.0
fandisk 1000 curvature:max_stretch=4 0.78 9.2
fandisk 1000 uniform:4,0,0,1,0,1 0.85 19.0
fandisk 4000 isotropic 0.89 24.2
fandisk 4000 curvature:max_stretch=4 0.84 16.7
fandisk 4000 uniform:4,0,0,1,0,1 0.88 21.5
knot2 1000 isotropic 0.85 22.4
knot2 1000 curvature:max_stretch=4 0.85 22.2
knot2 1000 uniform:4,0,0,1,0,1 0.83 21.6
knot2 4000 isotropic 0.89 30.0
knot2 4000 curvature:max_stretch=4 0.87 24.1
knot2 4000 uniform:4,0,0,1,0,1 0.86 23.2
camel 1000 isotropic 0.84 10.1
camel 1000 curvature:max_stretch=4 0.81 4.4
camel 1000 uniform:4,0,0,1,0,1 0.82 6.7
camel 4000 isotropic 0.87 13.0
camel 4000 curvature:max_stretch=4 0.85 8.8
camel 4000 uniform:4,0,0,1,0,1 0.86 5.3
dino 1000 isotropic 0.83 4.9
dino 1000 curvature:max_stretch=4 0.82 5.3
dino 1000 uniform:4,0,0,1,0,1 0.82 6.5
dino 4000 isotropic 0.86 10.1
dino 4000 curvature:max_stretch=4 0.85 13.1
dino 4000 uniform:4,0,0,1,0,1 0.86 9.5
man 1000 isotropic 0.80 10 exit4
man 1000 curvature:max_stretch=4 0.80 10 exit4
man 1000 uniform:4,0,0,1,0,1 0.80 10 exit4
man 4000 isotropic 0.80 10 exit4
man 4000 curvature:max_stretch=4 0.80 10 exit4
man 4000 uniform:4,0,0,1,0,1 0.80 10 exit4
blade 1000 isotropic 0.80 2.0
blade 1000 curvature:max_stretch=4 0.60 5.5
blade 1000 uniform:4,0,0,1,0,1 0.80 6.5
blade 4000 isotropic 0.83 7.1
blade 4000 curvature:max_stretch=4 0.76 9.8
blade 4000 uniform:4,0,0,1,0,1 0.83 6.8
double-torus-example 1000 isotropic 0.89 30.4
double-torus-example 1000 curvature:max_stretch=4 0.89 28.1
double-torus-example 1000 uniform:4,0,0,1,0,1 0.87 27.2
double-torus-example 4000 isotropic 0.91 27.3
double-torus-example 4000 curvature:max_stretch=4 0.90 23.6
double-torus-example 4000 uniform:4,0,0,1,0,1 0.89 22.8
# more of the data set with the program's default metric (curvature, stretch at most 10): two open
# sheets (horizons: theta_min 0.74 at the boundary, see the README's limitations), 106
# holes and genus 3 (elephant-with-holes), 4 holes, 3 components, genus 1 and 2
horizons 4000 curvature 0.85 0.5
elephant-with-holes 4000 curvature 0.84 7.6
armadillo 4000 curvature 0.85 14.8
mech-holes-shark 4000 curvature 0.86 18.0
triceratops 4000 curvature 0.85 12.6
rotor_small 4000 curvature 0.82 6.9
blobby_3cc 4000 curvature 0.87 14.9
femur 4000 curvature 0.83 2.3
# the 6D mode (Sec. 4.4), S = 0.03 times the bounding-box diagonal; quality measured in 6D
ellipsoid 1000 6d:0.61 0.92 32.0
ellipsoid 4000 6d:0.61 0.93 31.6
sphere 1000 6d:0.052 0.92 32.4
sphere 4000 6d:0.052 0.93 31.9
bunny00 1000 6d:0.048 0.88 31.4
bunny00 4000 6d:0.048 0.90 28.5
elephant 1000 6d:0.041 0.86 24.2
elephant 4000 6d:0.041 0.88 28.8
fandisk 1000 6d:0.044 0.86 20.4
fandisk 4000 6d:0.044 0.87 26.0
knot2 1000 6d:0.04 0.86 25.0
knot2 4000 6d:0.04 0.86 26.1
camel 1000 6d:0.043 0.86 16.0
# the corners of camel's mouth are hairpin folds (the normal turns by more than 180
# degrees over three creases within 0.001, the lips 0.00064 apart): with S = 0.043 the 6D density packs particles there closer
# than any dual triangle can follow the fold (S = 0.03 passes, S = 0.06 fails alike); the
# program must say where and what the input is like there, and write nothing
camel 4000 6d:0.043 0.85 10 exit4-fold
dino 1000 6d:0.18 0.85 13.5
dino 4000 6d:0.18 0.86 3.8
blade 1000 6d:3.9 0.90 29.7
blade 4000 6d:3.9 0.91 28.9
double-torus-example 1000 6d:0.39 0.87 24.6
double-torus-example 4000 6d:0.39 0.88 27.2
# features (README, "Boundaries, corners and sharp creases"): every corner an output vertex
# (checked), the same floors rule.  Sharp edges above 60 degrees on a CAD part, isotropic,
# curvature and 6D; on organic meshes, where the short chains of sharp edges are left out
# as noise (knot2: 40 of 648 chains kept); borders as features on open meshes (blade's
# root and tip, the holes of mech-holes-shark and blobby_3cc, horizons' two sheets) and a
# planar square (plane: 4 corners)
fandisk 1000 isotropic 0.810 16.2 sharp:60
fandisk 4000 isotropic 0.885 15.5 sharp:60
fandisk 4000 curvature 0.801 13.2 sharp:60
fandisk 1000 6d:0.044 0.790 14.8 sharp:60
fandisk 4000 6d:0.044 0.892 19.3 sharp:60
knot2 4000 isotropic 0.867 26.2 sharp:60
elephant 4000 isotropic 0.872 23.3 sharp:60
blade 4000 isotropic 0.832 14.4 features
mech-holes-shark 4000 curvature 0.865 10.2 features
blobby_3cc 4000 curvature 0.886 12.5 features
horizons 4000 curvature 0.831 13.6 features
plane 2000 isotropic 0.924 24.2 features
# repaired next to the features since session 10 (exit 4 before: regions of feature
# particles pinched or sharing two arcs); their smallest angles are at the features
# (pinion: theta_min 2.8 until curve particles were kept off their curve neighbours in
# session 12, Particle_system::curve_gap_fraction; 15.8 since the post-pass measures
# its angles in the metric field, session 15; dino: 1.3 degrees in a sector of a corner,
# 3.6 away from such sectors)
pinion 4000 curvature 0.793 12.6 sharp:60
dino 4000 curvature 0.825 1.3 sharp:60
CASES
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
