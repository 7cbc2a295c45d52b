#!/usr/bin/env bash
# Reproducing Zhong et al. 2013 (issue 15): every experiment of the paper that can be
# rebuilt here, from inputs this script generates or takes from CGAL's data set, with the
# paper's settings, into one Markdown report with pictures, ours beside the paper's numbers.
#
#   bash benchmark/Anisotropic_particle_remeshing/reproduce_paper.sh BUILD_DIR [OUT_DIR]
#        [--quick] [--vorpalite PATH] [--mmgs PATH] [--acvd PATH] [--threads T]
#
# BUILD_DIR holds the Release build (examples/.../anisotropic_remesh,
# benchmark/.../benchmark_tools and particle_baselines); OUT_DIR (default: a new temporary folder) receives
# report.md, the pictures (*.svg), the inputs, outputs and JSON reports.  The peers
# (vorpalite, mmgs, ACVD's AnisotropicRemeshingQ) default to ../shared/peers/bin/ beside
# the source tree and are skipped when absent or when they do not start.
# --quick: the reduced run (small sizes, no peers) that checks the report's format, that
# every experiment ran, and the ordering of Fig. 4 (Eq. 21 gives the lowest G_area
# standard deviation); exit 1 when one of these fails.  (Fig. 16 needs the build's
# benchmark/.../particle_baselines; the reduced run checks that it ran, not its ordering,
# which does not hold here: see the report.)
# Plain python3 (no numpy).  Experiments run one after the other (each uses all cores, or
# --threads T).  What each experiment is: doc/Anisotropic_particle_remeshing/Reproducing_the_paper.txt.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
COMMAND_LINE="bash benchmark/Anisotropic_particle_remeshing/reproduce_paper.sh $*"

BUILD="" OUT="" QUICK=0 THREADS=0
PEERS="$ROOT/../shared/peers"
VORPALITE="$PEERS/bin/vorpalite" MMGS="$PEERS/bin/mmgs_O3" ACVD="$PEERS/bin/AnisotropicRemeshingQ"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1; shift ;;
    --vorpalite) VORPALITE="$2"; shift 2 ;;
    --mmgs) MMGS="$2"; shift 2 ;;
    --acvd) ACVD="$2"; shift 2 ;;
    --threads) THREADS="$2"; shift 2 ;;
    -h|--help) sed -n 2,20p "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) echo "reproduce_paper.sh: unknown option $1" >&2; exit 2 ;;
    *) if [ -z "$BUILD" ]; then BUILD="$1"; elif [ -z "$OUT" ]; then OUT="$1";
       else echo "reproduce_paper.sh: too many arguments" >&2; exit 2; fi; shift ;;
  esac
done
[ -n "$BUILD" ] || { sed -n 2,20p "${BASH_SOURCE[0]}" >&2; exit 2; }
BUILD="$(realpath "$BUILD")"
PROGRAM="$BUILD/examples/Anisotropic_particle_remeshing/anisotropic_remesh"
TOOLS="$BUILD/benchmark/Anisotropic_particle_remeshing/benchmark_tools"
for b in "$PROGRAM" "$TOOLS"; do
  [ -x "$b" ] || { echo "reproduce_paper.sh: $b not found (build BUILD_DIR first)" >&2; exit 2; }
done
OUT="${OUT:-$(mktemp -d)}"
mkdir -p "$OUT"
OUT="$(realpath "$OUT")"
IN="$OUT/inputs"
mkdir -p "$IN"
rm -f "$OUT/runs.tsv" "$OUT/peers.tsv" "$OUT/fig8.txt" "$OUT/report.md"
STARTED=$(date +%s.%N)

# ---- the paper's own numbers: the only figures typed by hand (Zhong et al. 2013, from
# /work/shared/paper/particle_based_anisotropic_surface_meshing.md unless the source says
# otherwise).  key  quantity  value  source
cat > "$OUT/paper_numbers.tsv" <<'EOF'
table2	time_s	155.84	Table 2, Ours (Cyclide, 8,000 vertices, 50 iterations, one core of a Xeon X5160 3.0 GHz)
table2	G_min	0.0930	Table 2, Ours
table2	G_avg	0.8666	Table 2, Ours
table2	theta_min	5.0327	Table 2, Ours
table2	theta_avg	49.6754	Table 2, Ours
table2	pct_below_30	0.0446	Table 2, Ours
table2_duwang	time_s	19538.86	Table 2, Du and Wang's (continuous ACVT)
table2_duwang	G_min	0.1065	Table 2, Du and Wang's
table2_duwang	G_avg	0.8590	Table 2, Du and Wang's
table2_duwang	theta_min	5.2914	Table 2, Du and Wang's
table2_duwang	theta_avg	48.7769	Table 2, Du and Wang's
table2_duwang	pct_below_30	0.1563	Table 2, Du and Wang's
table2_valette	time_s	863.15	Table 2, Valette et al.'s (discrete ACVT)
table2_valette	G_min	0.0875	Table 2, Valette et al.'s
table2_valette	G_avg	0.8286	Table 2, Valette et al.'s
table2_valette	theta_min	5.2440	Table 2, Valette et al.'s
table2_valette	theta_avg	46.3001	Table 2, Valette et al.'s
table2_valette	pct_below_30	0.2720	Table 2, Valette et al.'s
zhong2014	time_s	310	Zhong et al. 2014, Cyclide, 100 iterations (as quoted in README.md's quality table, not in the 2013 paper)
zhong2014	G_min	0.377	Zhong et al. 2014 (README.md)
zhong2014	G_avg	0.907	Zhong et al. 2014 (README.md)
zhong2014	theta_min	22.6	Zhong et al. 2014 (README.md)
zhong2014	theta_avg	52.5	Zhong et al. 2014 (README.md)
zhong2014	pct_below_30	0.0187	Zhong et al. 2014 (README.md)
table1_cyclide	time_s	155.84	Table 1, Cyclide (Fig. 1): 129,600 -> 8,000 vertices, stretch [1, 18], 50 iterations
table1_ellipsoid	time_s	102.38	Table 1, Ellipsoid (Fig. 10): 40,962 -> 6,000 vertices, stretch [1, 100], 100 iterations
fig9	time_s	505.79	Sec. 5.2, Fig. 9: Human Head, 53,696 triangles, 10,000 particles, 100 iterations
sec53	time_s	38.97	Sec. 5.3, Fig. 12: Mechanism, 714,508 triangles, 50,000 particles, 100 iterations, 8 threads (i7-3720QM)
sec53_vorpaline	time_s	28.92	Sec. 5.3: Vorpaline on the Mechanism, 5 Lloyd + 30 L-BFGS iterations, 8 threads (i7-2720QM)
table3_cyclide	hausdorff_pct	0.000819	Table 3, Cyclide (129,600 -> 8,000)
table3_fig2	hausdorff_pct	0.002307	Table 3, Ellipsoid (Fig. 2) (10,242 -> 1,000)
table3_fig10	hausdorff_pct	0.000529	Table 3, Ellipsoid (Fig. 10) (40,962 -> 6,000)
table3_mechanism	hausdorff_pct	0.001439	Table 3, Mechanism (357,250 -> 50,000)
fig15_valette	G_min	4.1851e-05	Sec. 6.1: Valette et al. on the circular field, unit square as 509,184 triangles
fig15_valette	G_avg	0.7245	Sec. 6.1 (509,184 triangles)
fig15_valette	theta_min	0.0017	Sec. 6.1 (509,184 triangles)
fig15_valette	theta_avg	38.6006	Sec. 6.1 (509,184 triangles)
fig15_valette	pct_below_30	21.75	Sec. 6.1 (509,184 triangles)
fig15_valette	time_s	13195.80	Sec. 6.1 (509,184 triangles)
fig16_ours	iterations	500	Sec. 6.2, Fig. 16: ours on Stretch in [2.53, 10], 1,000 particles, "converged in 500 iterations" (Matlab)
fig16_ours	time_s	674.17	Sec. 6.2: ours, the same run
fig16_bossen	iterations	10000	Sec. 6.2: Bossen and Heckbert's method, the same field, "needs 10,000 iterations"
fig16_bossen	time_s	8702.26	Sec. 6.2: Bossen and Heckbert's method
fig16_shimada	iterations	5460	Sec. 6.2: Shimada et al.'s method, the same field, "needs 5,460 iterations"
fig16_shimada	time_s	12702.26	Sec. 6.2: Shimada et al.'s method
EOF

# ---- machine, commit, date -------------------------------------------------------------
COMMIT="$(git -C "$ROOT" rev-parse HEAD 2>/dev/null || echo unknown)"
if [ "$COMMIT" != unknown ] && [ -n "$(git -C "$ROOT" status --porcelain 2>/dev/null)" ]; then
  COMMIT="$COMMIT (with uncommitted changes)"
fi
BIN_COMMIT="$(git -C "$(dirname "$BUILD")" rev-parse HEAD 2>/dev/null || echo unknown)"
python3 - "$OUT/meta.json" <<EOF
import json, sys
json.dump({"command": """$COMMAND_LINE""", "mode": "quick" if $QUICK else "full",
           "commit": """$COMMIT""", "binaries": """$BUILD""", "binaries_tree_commit": """$BIN_COMMIT""",
           "date": """$(date -u '+%Y-%m-%d %H:%M:%S UTC')""", "nproc": """$(nproc)""",
           "cpu": """$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')""",
           "load": """$(cut -d' ' -f1-3 /proc/loadavg)""", "threads": $THREADS}, open(sys.argv[1], "w"), indent=1)
EOF

# ---- CGAL's data set ------------------------------------------------------------------
DATA=""
# (APR_DATA_DIRS: the folders searched, before the tarball of Debian's libcgal-dev is extracted)
for d in ${APR_DATA_DIRS:-/usr/share/cgal/data/meshes /usr/share/doc/libcgal-demo/examples/data/meshes /tmp/data/data/meshes}; do
  [ -f "$d/head.off" ] && [ -f "$d/fandisk.off" ] && DATA="$d" && break
done
if [ -z "$DATA" ] && [ -f /usr/share/doc/libcgal-dev/data.tar.gz ]; then
  tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$IN" data/meshes/head.off data/meshes/fandisk.off 2>/dev/null || true
  [ -f "$IN/data/meshes/head.off" ] && DATA="$IN/data/meshes"
fi
[ -n "$DATA" ] || echo "reproduce_paper.sh: CGAL's data set not found (Debian's libcgal-dev or libcgal-demo): Fig. 9 and Sec. 5.3 skipped" >&2

# ---- peers: present and able to start ---------------------------------------------------
peer_ok() {   # PATH: an executable whose shared libraries are all found (ldd, with its lib/)
  [ -x "$1" ] || return 1
  LD_LIBRARY_PATH="$(dirname "$(dirname "$1")")/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" ldd "$1" > "$OUT/peer_probe.log" 2>&1 || true
  ! grep -q "not found" "$OUT/peer_probe.log"
}
# the peers' conversion tools need numpy: Debian's python3-numpy, in /usr/bin/python3
TOOLPY=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import numpy" 2>/dev/null; then TOOLPY="$p"; break; fi
done
have_vorpalite=0 have_mmgs=0 have_acvd=0
if [ $QUICK = 0 ]; then
  peer_ok "$VORPALITE" && have_vorpalite=1 || echo "# vorpalite not usable ($VORPALITE): skipped" >&2
  peer_ok "$MMGS" && [ -n "$TOOLPY" ] && [ -f "$PEERS/tools/meshconv.py" ] && [ -f "$PEERS/tools/tensor_to_sol.py" ] \
    && have_mmgs=1 || echo "# mmgs, its tools or numpy (python3-numpy) not usable ($MMGS): skipped" >&2
  if peer_ok "$ACVD"; then have_acvd=1; else
    echo "# ACVD not usable ($ACVD: $(grep -m1 'not found' "$OUT/peer_probe.log" | tr -s ' \t' ' ' || echo missing)): skipped" >&2
  fi
fi
echo -e "vorpalite\t$have_vorpalite\t$VORPALITE\nmmgs\t$have_mmgs\t$MMGS\nacvd\t$have_acvd\t$ACVD" > "$OUT/peers_found.tsv"
rm -f "$OUT/acvd_probe.txt"
if [ $QUICK = 0 ] && [ $have_acvd = 0 ] && [ -x "$ACVD" ]; then
  echo "its shared library $(grep -m1 'not found' "$OUT/peer_probe.log" | tr -s ' \t' ' ' | sed 's/^ //')" > "$OUT/acvd_probe.txt"
fi

elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

# ---- one run of the program -------------------------------------------------------------
# run ID EXPERIMENT LABEL INPUT [options...]: -o ID.off --report ID.json --svg ID.svg; one
# line of runs.tsv: id, experiment, label, exit code, wall seconds, the exact command
run() {
  local id="$1" exp="$2" label="$3" input="$4"; shift 4
  local cmd=("$PROGRAM")
  [ -n "$input" ] && cmd+=("$input")
  cmd+=("$@" --threads "${RUN_THREADS:-$THREADS}" -o "$OUT/$id.off" --report "$OUT/$id.json" --svg "$OUT/$id.svg" --quiet)
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  nice "${cmd[@]}" > "$OUT/$id.log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  local printed; printed="$(printf '%q ' "${cmd[@]}" | sed "s|$OUT/|\$OUT/|g; s|$BUILD/|\$BUILD/|g")"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$exp" "$label" "$rc" "$(elapsed "$t0" "$t1")" "$printed" >> "$OUT/runs.tsv"
  echo "$id: exit $rc, $(elapsed "$t0" "$t1") s" >&2
}
# peer ID EXPERIMENT PROGRAM OUTPUT MEASURE_INPUT MEASURE_TENSORS command...: times the
# command, then benchmark_tools measure OUTPUT in the metric; one line of peers.tsv
peer() {
  local id="$1" exp="$2" name="$3" output="$4" minput="$5" mtensors="$6"; shift 6
  local t0 t1 rc=0 m=""
  t0=$(date +%s.%N)
  nice "$@" > "$OUT/$id.log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  if [ $rc = 0 ] && [ -f "$output" ]; then m="$("$TOOLS" measure "$output" "$minput" "$mtensors" 2>>"$OUT/$id.log" | tail -1)" || rc=9; fi
  local printed; printed="$(printf '%q ' "$@" | sed "s|$OUT/|\$OUT/|g")"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$exp" "$name" "$rc" "$(elapsed "$t0" "$t1")" "$m" "$printed" >> "$OUT/peers.tsv"
  echo "$id ($name): exit $rc, $(elapsed "$t0" "$t1") s" >&2
}
measure_line() {   # ID OUTPUT INPUT TENSORS: our own output measured as the peers' are
  local m; m="$("$TOOLS" measure "$2" "$3" "$4" 2>/dev/null | tail -1)" || m=""
  printf '%s\t%s\n' "$1" "$m" >> "$OUT/measures.tsv"
}
rm -f "$OUT/measures.tsv"
py() { python3 "$HERE/paper_inputs.py" "$@"; }

# ---- sizes ---------------------------------------------------------------------------------
if [ $QUICK = 1 ]; then
  N5=500 N6=800 N7=2000 N2=1000 L10=4 N10=1000 CYC=120 NC=2000 N9=2000 N15=2000 SUB=0 N53=2000
else
  N5=2000 N6=3000 N7=20000 N2=1000 L10=6 N10=6000 CYC=360 NC=8000 N9=10000 N15=20000 SUB=3 N53=50000
fi

# ---- inputs --------------------------------------------------------------------------------
py fig4 "$IN"
python3 "$HERE/make_planar_inputs.py" "$IN"           # square.off 160 x 160, fig5, fig6, circular
py square "$IN" 190 134                               # Fig. 15: 50,920 triangles
py plate "$IN"                                        # Fig. 7
py ellipsoid "$IN" 10 5 ellipsoid_fig2                # Fig. 2: (10,1,1), 10,242 vertices
py ellipsoid "$IN" 100 "$L10" ellipsoid_fig10         # Fig. 10: (100,1,1), 40,962 vertices
"$TOOLS" write-input cyclide "$IN/cyclide.off" "$IN/cyclide.tensor" "$CYC" > /dev/null
if [ -n "$DATA" ]; then
  cp "$DATA/head.off" "$IN/head.off"
  if [ "$SUB" -gt 0 ]; then py subdivide "$DATA/fandisk.off" "$IN/fandisk_sub.off" "$SUB"
  else cp "$DATA/fandisk.off" "$IN/fandisk_sub.off"; fi
fi
if [ $QUICK = 1 ]; then
  # the Fig. 5 / 6 metrics on a coarser grid: the extraction's cost follows the input's
  # faces at high stretch (README, issue 12), not the particles
  python3 - "$IN" <<'EOF'
import os, sys
out = sys.argv[1]
n = 40
verts = [(i / n, j / n) for j in range(n + 1) for i in range(n + 1)]
with open(os.path.join(out, "square40.off"), "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(verts), 2 * n * n))
    f.writelines("%.17g %.17g 0\n" % v for v in verts)
    for j in range(n):
        for i in range(n):
            a, b, c, d = j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i
            f.write("3 %d %d %d\n3 %d %d %d\n" % ((a, b, c, a, c, d) if (i + j) % 2 == 0 else (a, b, d, b, c, d)))
with open(os.path.join(out, "square40_fig5.tensor"), "w") as f:
    f.writelines("1000000 0 1\n" for _ in verts)
with open(os.path.join(out, "square40_fig6.tensor"), "w") as f:
    f.writelines("%.17g 0 1\n" % ((1.0 + 99.0 * x) ** 2) for x, _ in verts)
EOF
  SQUARE="$IN/square40.off" FIG5="$IN/square40_fig5.tensor" FIG6="$IN/square40_fig6.tensor"
else
  SQUARE="$IN/square.off" FIG5="$IN/square_fig5.tensor" FIG6="$IN/square_fig6.tensor"
fi

# ---- the experiments -------------------------------------------------------------------------
for f in eq21 eq24 eq25; do
  run "fig4_$f" fig4 "force $f" "$IN/square60.off" --metric "file:$IN/fig4.tensor" -n 340 --seed 1 --force "$f"
done
run fig5 fig5 "diag(1000^2, 1)" "$SQUARE" --metric "file:$FIG5" -n "$N5"
run fig6 fig6 "Stretch(x) in [1, 100]" "$SQUARE" --metric "file:$FIG6" -n "$N6"
run fig7 fig7 "plate with 5 holes, combined field, Q' = sqrt(M)" "$IN/plate.off" --metric "file:$IN/plate_combined.tensor" -n "$N7" \
  --output-metric "$OUT/fig7_metric.tensor"
# Fig. 8: the same metric given by its designed root Q = S R (plate_combined.root, Q^T Q the
# tensors above), which the force then uses instead of Q' = sqrt(M)
run fig8_q fig7 "plate with 5 holes, combined field, Q = S R" "$IN/plate.off" --metric "root:$IN/plate_combined.root" -n "$N7" \
  --output-metric "$OUT/fig8_q_metric.tensor"
CORE_TESTS="$BUILD/test/Anisotropic_particle_remeshing/test_apr_core"
if [ -x "$CORE_TESTS" ]; then
  "$CORE_TESTS" --gtest_filter=Optimizer.DesignedRootAndSquareRootGiveCloseQuality 2>&1 | grep "designed root" > "$OUT/fig8.txt" || true
fi
run fig2_aniso fig2 "(10,1,1), Eq. 30, stretch [1, 10]" "$IN/ellipsoid_fig2.off" --metric "file:$IN/ellipsoid_fig2.tensor" -n "$N2"
run fig2_iso fig2 "(10,1,1), isotropic" "$IN/ellipsoid_fig2.off" --metric isotropic -n "$N2"
run fig10 fig10 "(100,1,1), Eq. 30, stretch [1, 100]" "$IN/ellipsoid_fig10.off" --metric "file:$IN/ellipsoid_fig10.tensor" -n "$N10"
# the "End Part" pictures of Figs. 2 and 10: the same runs seen along the long axis
if [ $QUICK = 0 ]; then
  run fig2_aniso_end fig2 "end part" "$IN/ellipsoid_fig2.off" --metric "file:$IN/ellipsoid_fig2.tensor" -n "$N2" --view 1,0,0
  run fig10_end fig10 "end part" "$IN/ellipsoid_fig10.off" --metric "file:$IN/ellipsoid_fig10.tensor" -n "$N10" --view 1,0,0
fi
run cyclide table2 "Dupin cyclide ${CYC}x${CYC}, exact Eq. 30, stretch [1, 18], 50 iterations" "$IN/cyclide.off" \
  --metric "file:$IN/cyclide.tensor" -n "$NC" --iterations 50
if [ -n "$DATA" ]; then
  run fig9 fig9 "head.off, density (abs(K_min) + abs(K_max)) / 2" "$IN/head.off" --metric density -n "$N9" --iterations 100
fi
run fig15 fig15 "unit square 190 x 134 (50,920 triangles), circular field Eq. 31" "$IN/square190x134.off" \
  --metric "file:$IN/square190x134_circular.tensor" -n "$N15"
run fig15_300 fig15 "the same, 300 iterations (the paper's run converged)" "$IN/square190x134.off" \
  --metric "file:$IN/square190x134_circular.tensor" -n "$N15" --iterations 300
# Table 1 on one thread, as the paper's single-core times
RUN_THREADS=1 run cyclide_1t table1 "Dupin cyclide, as above, one thread" "$IN/cyclide.off" \
  --metric "file:$IN/cyclide.tensor" -n "$NC" --iterations 50
RUN_THREADS=1 run fig10_1t table1 "(100,1,1), as above, one thread" "$IN/ellipsoid_fig10.off" \
  --metric "file:$IN/ellipsoid_fig10.tensor" -n "$N10"
if [ -n "$DATA" ]; then
  RUN_THREADS=1 run fig9_1t table1 "head.off, as above, one thread" "$IN/head.off" --metric density -n "$N9" --iterations 100
fi
S6=""
if [ -n "$DATA" ]; then
  # S = 3 % of the bounding-box diagonal (the corpus's 6D lines; Sec. 4.4 leaves s to the user)
  S6="$(py diagonal "$IN/fandisk_sub.off" 0.03)"
  run sec53 sec53 "fandisk, $SUB midpoint subdivisions, 6D S = $S6 (3 % of the diagonal), 100 iterations" \
    "$IN/fandisk_sub.off" --metric "6d:$S6" -n "$N53" --iterations 100
fi

# ---- Fig. 16: ours against Bossen-Heckbert 1996 and Shimada et al. 1997 (particle_baselines) -----
# fig16 ID A B N [options...]: particle_baselines on Stretch in [A, B] with N particles;
# OUT/ID.txt its summary lines, OUT/ID_METHOD.tsv its curves; one line of fig16.tsv: id,
# A, B, N, exit code, wall seconds, the exact command
BASELINES="$BUILD/benchmark/Anisotropic_particle_remeshing/particle_baselines"
rm -f "$OUT/fig16.tsv"
fig16() {
  local id="$1" a="$2" b="$3" n="$4"; shift 4
  local cmd=("$BASELINES" --stretch "$a" "$b" --vertices "$n" --seed 1 --out "$OUT/$id" "$@")
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  nice "${cmd[@]}" > "$OUT/$id.txt" 2> "$OUT/$id.log" || rc=$?
  t1=$(date +%s.%N)
  local printed; printed="$(printf '%q ' "${cmd[@]}" | sed "s|$OUT/|\$OUT/|g; s|$BUILD/|\$BUILD/|g")"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$a" "$b" "$n" "$rc" "$(elapsed "$t0" "$t1")" "$printed" >> "$OUT/fig16.tsv"
  echo "$id: exit $rc, $(elapsed "$t0" "$t1") s" >&2
}
# fig16_variant ID LABEL A B N [options...]: the same with other seeds or other constants
# of the baselines (no curves); one line of fig16_variants.tsv: id, label, A, B, N, exit
# code, wall seconds, command
rm -f "$OUT/fig16_variants.tsv"
fig16_variant() {
  local id="$1" label="$2" a="$3" b="$4" n="$5"; shift 5
  local cmd=("$BASELINES" --stretch "$a" "$b" --vertices "$n" --no-curves "$@")
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  nice "${cmd[@]}" > "$OUT/$id.txt" 2> "$OUT/$id.log" || rc=$?
  t1=$(date +%s.%N)
  local printed; printed="$(printf '%q ' "${cmd[@]}" | sed "s|$OUT/|\$OUT/|g; s|$BUILD/|\$BUILD/|g")"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$label" "$a" "$b" "$n" "$rc" "$(elapsed "$t0" "$t1")" "$printed" >> "$OUT/fig16_variants.tsv"
  echo "$id: exit $rc, $(elapsed "$t0" "$t1") s" >&2
}
if [ -x "$BASELINES" ]; then
  if [ $QUICK = 1 ]; then   # the loosest tolerance only, no curves for [2.53, 10]: 2.2 s instead of 6.5
    fig16 fig16_low 1 3.95 340 --tau 0.01
    fig16 fig16_high 2.53 10 1000 --no-curves --tau 0.01
  else
    fig16 fig16_low 1 3.95 340
    fig16 fig16_high 2.53 10 1000
    # how much the iteration counts depend on the initialization and on the baselines' constants
    for c in "low 1 3.95 340" "high 2.53 10 1000"; do
      set -- $c
      for seed in 2 3; do fig16_variant "fig16_${1}_seed$seed" "seed $seed" "$2" "$3" "$4" --seed "$seed"; done
      for o in 0.1 0.3; do
        fig16_variant "fig16_${1}_omega$o" "Bossen-Heckbert omega = $o (default 0.2)" "$2" "$3" "$4" --seed 1 \
          --methods bossen --bh-omega "$o" --max-iterations 10000
      done
      for d in 0.2 0.4; do
        fig16_variant "fig16_${1}_dt$d" "Shimada dt = $d (default 0.3)" "$2" "$3" "$4" --seed 1 \
          --methods shimada --sh-dt "$d" --max-iterations 10000
      done
    done
  fi
else
  echo "reproduce_paper.sh: $BASELINES not found: Fig. 16 skipped" >&2
fi

# ---- peers (full run only) -------------------------------------------------------------------------
if [ $have_mmgs = 1 ]; then
  # the metric scaled for about NC vertices, then once more with the count obtained (as run_peers.sh)
  if "$TOOLPY" "$PEERS/tools/meshconv.py" "$IN/cyclide.off" "$OUT/mmgs_cyclide_in.mesh" > /dev/null &&
     "$TOOLPY" "$PEERS/tools/tensor_to_sol.py" "$IN/cyclide.off" "$IN/cyclide.tensor" "$OUT/mmgs_cyclide_in.sol" "$NC" > /dev/null &&
     nice "$MMGS" -in "$OUT/mmgs_cyclide_in.mesh" -sol "$OUT/mmgs_cyclide_in.sol" -out "$OUT/mmgs_cyclide.mesh" -hausd 1 > /dev/null 2>&1 &&
     "$TOOLPY" "$PEERS/tools/meshconv.py" "$OUT/mmgs_cyclide.mesh" "$OUT/mmgs_cyclide.off" > /dev/null &&
     got="$(awk 'NR == 2 { print $1; exit }' "$OUT/mmgs_cyclide.off")" &&
     "$TOOLPY" "$PEERS/tools/tensor_to_sol.py" "$IN/cyclide.off" "$IN/cyclide.tensor" "$OUT/mmgs_cyclide_in.sol" "$NC" \
       --corr "$(awk -v n="$NC" -v g="$got" 'BEGIN { print n / (g > 0 ? g : 1) }')" > /dev/null; then
  peer mmgs_cyclide table2 mmgs "$OUT/mmgs_cyclide.off" "$IN/cyclide.off" "$IN/cyclide.tensor" \
    bash -c "\"$MMGS\" -in \"$OUT/mmgs_cyclide_in.mesh\" -sol \"$OUT/mmgs_cyclide_in.sol\" -out \"$OUT/mmgs_cyclide.mesh\" -hausd 1 && \"$TOOLPY\" \"$PEERS/tools/meshconv.py\" \"$OUT/mmgs_cyclide.mesh\" \"$OUT/mmgs_cyclide.off\""
  else echo "# mmgs: its input conversion failed: skipped" >&2; fi
fi
if [ $have_vorpalite = 1 ] && [ -n "$DATA" ]; then
  # the 6D normal lift of Levy-Bonneel 2012; anisotropy A: geogram scales the normals by
  # 0.02 A times the diagonal, so A = 1.5 is S = 3 % (an assumption about geogram's scaling)
  py identity "$IN/fandisk_sub.off" "$IN/fandisk_sub_identity.tensor"
  peer vorpalite_sec53 sec53 vorpalite "$OUT/vorpalite_sec53.off" "$IN/fandisk_sub.off" "$IN/fandisk_sub_identity.tensor" \
    env "LD_LIBRARY_PATH=$(dirname "$(dirname "$VORPALITE")")/lib" "$VORPALITE" "$IN/fandisk_sub.off" "$OUT/vorpalite_sec53.off" \
    "pts=$N53" "remesh:anisotropy=1.5"
  measure_line sec53 "$OUT/sec53.off" "$IN/fandisk_sub.off" "$IN/fandisk_sub_identity.tensor"
fi
if [ $have_acvd = 1 ]; then
  python3 - "$IN/square190x134_circular.tensor" "$IN/square190x134_circular3d.tensor" <<'EOF'
import sys
with open(sys.argv[1]) as f, open(sys.argv[2], "w") as g:
    for line in f:
        a, b, c = line.split()
        g.write("%s %s 0 %s 0 1\n" % (a, b, c))
EOF
  peer acvd_fig15 fig15 ACVD "$OUT/acvd_fig15Remeshing.ply" "$IN/square190x134.off" "$IN/square190x134_circular3d.tensor" \
    env "LD_LIBRARY_PATH=$(dirname "$(dirname "$ACVD")")/lib" "$ACVD" "$IN/square190x134.off" "$N15" 0 -s 0 -o "$OUT/acvd_fig15"
fi

ENDED=$(date +%s.%N)
python3 - "$OUT/meta.json" "$(elapsed "$STARTED" "$ENDED")" "$S6" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1])); m["total_wall_s"] = float(sys.argv[2]); m["six_d_scale"] = sys.argv[3]
json.dump(m, open(sys.argv[1], "w"), indent=1)
EOF
CHECK=()
[ $QUICK = 1 ] && CHECK=(--check)
python3 "$HERE/paper_report.py" "$OUT" "${CHECK[@]}"
