#!/usr/bin/env bash
# Tests of the anisotropic_remesh program (FORMATS.md, sections 2 and 3): exit codes,
# one clear error line naming the problem, no output file on failure, the effect of
# options on the outputs.  Usage: test_cli.sh PROGRAM  (run by CTest)
set -u
prog="$(readlink -f "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
pass=0
fail=0

ok()   { pass=$((pass + 1)); }
bad()  { fail=$((fail + 1)); echo "FAILED: $*"; }

# expect CODE REGEX -- ARGS... : exit code, a stderr line matching REGEX, no out.* file
expect() {
  local code="$1" regex="$2"; shift 3
  rm -f out.* report.json
  "$prog" "$@" -o out.off --report report.json --quiet > stdout.txt 2> stderr.txt
  local got=$?
  if [ "$got" -ne "$code" ]; then bad "'$*': exit $got, expected $code; stderr: $(cat stderr.txt)"; return; fi
  if ! grep -Eq "$regex" stderr.txt; then bad "'$*': stderr does not match '$regex': $(cat stderr.txt)"; return; fi
  if [ "$code" -ne 0 ] && { [ -e out.off ] || [ -e report.json ] || ls .out.* > /dev/null 2>&1; }; then
    bad "'$*': an output file exists after a failure"; return
  fi
  ok
}

# small inputs
cat > tet.off <<'EOF'
OFF
4 4 0
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
EOF
cat > square.off <<'EOF'
OFF
9 8 0
0 0 0
0.5 0 0
1 0 0
0 0.5 0
0.5 0.5 0
1 0.5 0
0 1 0
0.5 1 0
1 1 0
3 0 1 4
3 0 4 3
3 1 2 5
3 1 5 4
3 3 4 7
3 3 7 6
3 4 5 8
3 4 8 7
EOF
printf 'OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n' > nan.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n' > truncated.off
printf '1 0 1\n1 0 1\n' > short_metric.txt
for i in 1 2 3 4 5 6 7 8 9; do echo "1 0 1"; done > good_metric.txt
for i in 1 2 3 4 5 6 7 8; do echo "1 0 1"; done > negative_line.txt
echo "1 0 -1" >> negative_line.txt
( for i in 1 2 3 4; do echo "1 0 1"; done; echo "1 0 abc"; for i in 1 2 3 4; do echo "1 0 1"; done ) > nonnumber.txt

# --- bad command line: exit 2 ---
expect 2 "unknown --metric" -- --metric bogus
expect 2 "vertices must be at least 3" -- -n 2
expect 2 "force must be" -- --force eq99
expect 2 "unrecognised|unrecognized" -- --no-such-option
expect 2 "max_stretch" -- --metric curvature:max_stretch=abc
expect 2 "needs a path" -- --metric file:

# --- bad input: exit 3 ---
expect 3 "missing\.off" -- missing.off
expect 3 "nan\.off" -- nan.off --metric isotropic
expect 3 "truncated\.off" -- truncated.off --metric isotropic
expect 3 "short_metric\.txt" -- square.off --metric file:short_metric.txt -n 20
expect 3 "negative_line\.txt:9" -- square.off --metric file:negative_line.txt -n 20
expect 3 "nonnumber\.txt:5" -- square.off --metric file:nonnumber.txt -n 20
expect 3 "metric specification.*not positive definite" -- square.off --metric uniform:1,0,-1 -n 20
expect 3 "number of vertices" -- square.off --metric isotropic -n 30000000
"$prog" square.off --metric isotropic -n 20 -o /nonexistent/dir/out.off --quiet 2> stderr.txt
[ $? -eq 3 ] && grep -q "does not exist" stderr.txt && ok || bad "unwritable output: $(cat stderr.txt)"

# --- success on a planar square, with every output ---
rm -f out.* report.json
if "$prog" square.off --metric uniform:100,0,1 -n 60 --iterations 30 -o out.ply --report report.json \
     --svg square.svg --histogram hist.svg --quiet > stdout.txt 2> stderr.txt; then
  ok
  [ -s out.ply ] && head -c 400 out.ply | grep -q "property double G" && ok || bad "PLY without the G property"
  [ ! -s stderr.txt ] && ok || bad "--quiet printed on stderr: $(cat stderr.txt)"
  [ ! -s stdout.txt ] && ok || bad "--quiet printed a summary"
  grep -q "<svg" square.svg && ok || bad "no SVG picture"
  grep -q "<svg" hist.svg && ok || bad "no SVG histogram"
  python3 - report.json <<'EOF' && ok || bad "report content"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["parameters"]["target_vertices"] == 60, r["parameters"]
assert r["parameters"]["metric"] == "uniform:100,0,1"
assert r["output"]["vertices"] == 60, r["output"]
assert r["output"]["faces"] > 0
assert r["optimization"]["iterations"] <= 30
assert r["optimization"]["energy_final"] < r["optimization"]["energy_initial"]
q = r["quality"]
assert 0 < q["G_min"] <= q["G_avg"] <= 1, q
assert sum(q["angle_histogram"]["counts"]) == 3 * r["output"]["faces"]
assert r["topology"]["matches_input"] and r["topology"]["boundary_loops"] == 1
for k in ("load", "metric", "initialization", "optimization", "extraction", "total"):
    assert r["timing"][k] >= 0
EOF
else
  bad "planar square run failed: $(cat stderr.txt)"
fi

# --- the same seed gives the same mesh, another seed another one ---
"$prog" square.off --metric isotropic -n 40 --iterations 10 --seed 5 -o a.off --quiet
"$prog" square.off --metric isotropic -n 40 --iterations 10 --seed 5 -o b.off --quiet --threads 1
"$prog" square.off --metric isotropic -n 40 --iterations 10 --seed 6 -o c.off --quiet
cmp -s a.off b.off && ok || bad "same seed (and 1 vs all threads) gave different meshes"
cmp -s a.off c.off && bad "different seeds gave the same mesh" || ok

# --- never overwrite the input ---
cp square.off keep.off
"$prog" keep.off --metric isotropic -n 20 -o keep.off --quiet 2> stderr.txt
[ $? -eq 3 ] && cmp -s keep.off square.off && ok || bad "the input was overwritten or no error"

# --- --help ---
"$prog" --help > help.txt 2>&1 && grep -q "Examples" help.txt && grep -q -- "--metric" help.txt && ok || bad "--help"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
