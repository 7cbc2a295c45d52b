#!/usr/bin/env bash
# Robustness sweep: the program on every triangle mesh of CGAL's data set (Debian's
# libcgal-demo, data/meshes/) with at least MIN_FACES faces, one metric and one vertex
# count.  One line per mesh: exit code, inserted particles, theta_min and G_avg (or the
# error message), then a summary by exit code.  Not a regression test (the corpus is,
# run_corpus.sh): it shows where a user of the whole data set would land.
#
# Usage: run_data_set_sweep.sh PROGRAM [METRIC [VERTICES [MIN_FACES [DATA_TARBALL]]]]
#   defaults: curvature, 4000, 300, /usr/share/doc/libcgal-dev/data.tar.gz
# EXTRA_OPTIONS (environment): more options of every run, e.g.
#   EXTRA_OPTIONS="--no-features" run_data_set_sweep.sh PROGRAM   (the paper's method)
# (with the features, the program's default, a run whose features the mesh could not keep,
# remeshed without them, says "features dropped"; add --strict-features to count them as
# exit 4)
set -u
prog="$(readlink -f "$1")"
metric="${2:-curvature}"
n="${3:-4000}"
min_faces="${4:-300}"
tarball="${5:-/usr/share/doc/libcgal-dev/data.tar.gz}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
tar xzf "$tarball" --wildcards 'data/meshes/*.off' || exit 1
declare -A count
for f in data/meshes/*.off; do
  # the face count: third word of "OFF V F E", or second of the first line after "OFF"
  faces=$(awk 'NR == 1 && NF >= 3 { print $3; exit } NR > 1 && NF > 0 && $1 !~ /^#/ { print $2; exit }' "$f")
  [ -n "$faces" ] && [ "$faces" -ge "$min_faces" ] 2> /dev/null || continue
  name=$(basename "$f" .off)
  rc=0
  timeout 600 "$prog" "$f" -n "$n" --metric "$metric" --iterations 60 -o out.off --report report.json \
    --quiet ${EXTRA_OPTIONS:-} 2> err.txt || rc=$?
  count[$rc]=$(( ${count[$rc]:-0} + 1 ))
  if [ "$rc" -eq 0 ]; then
    echo "$name: rc 0 $(python3 -c "import json
r = json.load(open('report.json')); q = r['quality']
print('inserted %d theta_min %.2f G_avg %.3f faces %d' % (r['extraction']['inserted_particles'],
      q['theta_min_deg'], q['G_avg'], r['input']['faces'])
      + (' away_from_acute_corners %.2f' % q['theta_min_away_from_acute_corners_deg']
         if 'theta_min_away_from_acute_corners_deg' in q else '')
      + (' features dropped' if 'dropped' in r['features'] else ''))")"
  else
    echo "$name: rc $rc $(head -c 400 err.txt)"
  fi
  rm -f out.off report.json
done
for rc in "${!count[@]}"; do echo "exit code $rc: ${count[$rc]} meshes"; done | sort
