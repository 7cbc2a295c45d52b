#!/usr/bin/env bash
# The feature-conformity figures of the package (borders, corners, sharp creases), one
# line per case, from the program's JSON report:
#
#   bash benchmark/Anisotropic_particle_remeshing/run_features.sh PROGRAM [OUT_DIR]
#
# PROGRAM is build/examples/Anisotropic_particle_remeshing/anisotropic_remesh.  The planar
# inputs are made by make_planar_inputs.py (unit square as a 160 x 160 grid, an L-shaped
# domain with a hole), fandisk comes from CGAL's data set (Debian's libcgal-demo).
# Columns: the conformity (largest and mean distance from the input's feature edges to the
# output's edges, largest distance from an input corner to an output vertex, in % of the
# bounding-box diagonal; output area over input area), the quality in the metric (Sec. 4.5),
# the Hausdorff distance, the time of the remeshing, and the same run without features
# (without --features: the paper's method, the program's default) for its time and conformity.
set -euo pipefail
PROGRAM="$(realpath "${1:?usage: run_features.sh PROGRAM [OUT_DIR]}")"
OUT="${2:-$(mktemp -d)}"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mkdir -p "$OUT"
python3 "$HERE/make_planar_inputs.py" "$OUT"
DATA=""
for d in /usr/share/cgal/data/meshes /usr/share/doc/libcgal-demo/examples/data/meshes; do
  [ -f "$d/fandisk.off" ] && DATA="$d" && break
done
if [ -z "$DATA" ] && [ -f /usr/share/doc/libcgal-dev/data.tar.gz ]; then
  tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$OUT" data/meshes/fandisk.off 2>/dev/null || true
  [ -f "$OUT/data/meshes/fandisk.off" ] && DATA="$OUT/data/meshes"
fi

row() {   # name input n metric [extra options of the run with features...]
  local name="$1" input="$2" n="$3" metric="$4"; shift 4
  local r="$OUT/$name.json" r0="$OUT/${name}_nofeatures.json"
  "$PROGRAM" "$input" -n "$n" --metric "$metric" -o "$OUT/$name.off" --report "$r" --quiet --features "$@" \
    || { echo "$name: exit $?"; return 0; }
  "$PROGRAM" "$input" -n "$n" --metric "$metric" -o "$OUT/${name}_nofeatures.off" --report "$r0" --quiet \
    --no-features "$@" || true
  python3 - "$name" "$r" "$r0" <<'EOF'
import json, sys, os
name, r, r0 = sys.argv[1:4]
j = json.load(open(r))
c = j["features"]["conformity"]; q = j["quality"]
line = ("%-22s curves %3d corners %3d  feature max %.2e %% mean %.2e %%  corner max %.2e %%  area %.12f | "
        "G_avg %.4f theta_min %5.2f (%5.2f away from %d acute corner sectors) <30 %.3f%% | Hausdorff %.4f %% | "
        "%5d vertices | remeshing %.2f s"
        % (name, j["features"]["curves"], c["corners"], c["max_feature_distance_percent"],
           c["mean_feature_distance_percent"], c["max_corner_distance_percent"], c["area_ratio"],
           q["G_avg"], q["theta_min_deg"], q.get("theta_min_away_from_acute_corners_deg", -1),
           j["features"].get("acute_corners", {}).get("sectors_below_40_deg", -1), q["percent_min_angle_below_30"],
           j["hausdorff_percent_bbox_diagonal"], j["output"]["vertices"], j["timing"]["remeshing"]))
if os.path.exists(r0):
    k = json.load(open(r0)); c0 = k["features"]["conformity"]
    line += (" | without features: remeshing %.2f s, feature max %.2e %%, corner max %.2e %%, area %.6f, G_avg %.4f"
             % (k["timing"]["remeshing"], c0["max_feature_distance_percent"], c0["max_corner_distance_percent"],
                c0["area_ratio"], k["quality"]["G_avg"]))
print(line)
EOF
}

row square_circular_3000  "$OUT/square.off" 3000  "file:$OUT/square_circular.tensor"
row square_circular_20000 "$OUT/square.off" 20000 "file:$OUT/square_circular.tensor"
# the same until the optimizer converges (it stops at 100 iterations by default)
row square_circ_3000_300it  "$OUT/square.off" 3000  "file:$OUT/square_circular.tensor" --iterations 300
row square_circ_20000_300it "$OUT/square.off" 20000 "file:$OUT/square_circular.tensor" --iterations 300
row square_fig5_2000      "$OUT/square.off" 2000  "file:$OUT/square_fig5.tensor"
row square_fig6_3000      "$OUT/square.off" 3000  "file:$OUT/square_fig6.tensor"
row lshape_circular_3000  "$OUT/lshape.off" 3000  "file:$OUT/lshape_circular.tensor"
if [ -n "$DATA" ]; then
  row fandisk_isotropic_5000 "$DATA/fandisk.off" 5000 isotropic --sharp-angle 60
  row fandisk_curvature_4000 "$DATA/fandisk.off" 4000 curvature --sharp-angle 60
else
  echo "fandisk: CGAL's data set not found (apt-get install libcgal-demo)"
fi
echo "outputs and reports in $OUT"
