#!/usr/bin/env bash
# Side-by-side benchmark: anisotropic_remesh and, when they are there, vorpalite (geogram)
# and mmgs (MMG) on the same inputs, run in turn (A, B, C, A, B, C, ...), with the wall
# time (median of the runs), the peak memory (largest of the runs) and the paper's
# quality figures of each output, all measured by the package's own quality function
# (benchmark_tools measure: the input's tensors interpolated at each output vertex).
#
#   run_peers.sh BUILD_DIR [--vorpalite PATH] [--mmgs PATH] [--runs N] [--work DIR]
#                [--cases "ellipsoid cyclide dataset"]
#
# Inputs (written once into the work folder, default a new temporary folder):
#   ellipsoid  the program's built-in input (ellipsoid (10,1,1), 40,962 vertices) and its
#              curvature metric, as an OFF file and a tensor file -> 8,000 vertices
#   cyclide    the Dupin cyclide 360 x 360 (129,600 vertices) and its exact Eq. 30 metric
#              -> 8,000 vertices
#   dataset    elephant.off of CGAL's data set (Debian's libcgal-demo) with a designed
#              metric (stretch 4 along a direction turning once along the long axis,
#              benchmark_tools write-metric) -> 4,000 vertices
# Programs: ours with --metric file:TENSORS; vorpalite pts=N remesh:anisotropy=A (A = 20
# on the ellipsoid and the cyclide, 1 on the designed metric, which it cannot take: its
# anisotropy comes from its own normal lift); mmgs with the tensors turned into a full
# rank .sol metric by ../shared/peers/tools/tensor_to_sol.py, scaled once to the target
# count by a calibration run (not timed).  Peers default to ../shared/peers/bin relative
# to the repository; an absent one is skipped.  Peak memory: /usr/bin/time -f %M if
# available, else Python's resource module (maximum resident set of the child).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
PEERS="$ROOT/../shared/peers"
usage() { sed -n '2,27s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"; exit 2; }

[ $# -ge 1 ] || usage
BUILD="$1"; shift
VORPALITE="$PEERS/bin/vorpalite"
MMGS="$PEERS/bin/mmgs_O3"
RUNS=5
WORK=""
CASES="ellipsoid cyclide dataset"
while [ $# -gt 0 ]; do
  case "$1" in
    --vorpalite) VORPALITE="$2"; shift 2 ;;
    --mmgs) MMGS="$2"; shift 2 ;;
    --runs) RUNS="$2"; shift 2 ;;
    --work) WORK="$2"; shift 2 ;;
    --cases) CASES="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "run_peers.sh: unknown argument '$1'" >&2; usage ;;
  esac
done

PROGRAM="$BUILD/examples/Anisotropic_particle_remeshing/anisotropic_remesh"
TOOLS="$BUILD/benchmark/Anisotropic_particle_remeshing/benchmark_tools"
for f in "$PROGRAM" "$TOOLS"; do
  [ -x "$f" ] || { echo "run_peers.sh: $f is missing: cmake --build $BUILD --target anisotropic_remesh benchmark_tools" >&2; exit 1; }
done
TOOLDIR="$(dirname "$MMGS")/../tools"
have_vorpalite=0; [ -x "$VORPALITE" ] && have_vorpalite=1
have_mmgs=0; [ -x "$MMGS" ] && [ -f "$TOOLDIR/meshconv.py" ] && [ -f "$TOOLDIR/tensor_to_sol.py" ] && have_mmgs=1
# the peers' tools need numpy: Debian's python3 has it (python3-numpy), a pyenv one may not
TOOLPY=python3; [ -x /usr/bin/python3 ] && TOOLPY=/usr/bin/python3
[ $have_vorpalite = 1 ] || echo "# vorpalite not found ($VORPALITE): skipped"
[ $have_mmgs = 1 ] || echo "# mmgs or its tools not found ($MMGS, $TOOLDIR): skipped"
VORPALITE_LIB="$(cd "$(dirname "$VORPALITE")/.." 2>/dev/null && pwd)/lib"

[ -n "$WORK" ] || WORK="$(mktemp -d "${TMPDIR:-/tmp}/apr_peers.XXXXXX")"
mkdir -p "$WORK"
echo "# work folder: $WORK; $RUNS runs per program, in turn; $(nproc) cores"

# ---- timing: prints "wall_seconds peak_kilobytes" of one run of a command (its output
# goes to $WORK/last.log); the wall time is taken around the process, the peak memory
# from /usr/bin/time -f %M when it exists, else from the rusage of the child
run_timed() {
  python3 - "$WORK" "$@" <<'PY'
import os, resource, subprocess, sys, time
work, cmd = sys.argv[1], sys.argv[2:]
rss_file = os.path.join(work, "rss.txt")
if os.access("/usr/bin/time", os.X_OK):
    cmd = ["/usr/bin/time", "-f", "%M", "-o", rss_file] + cmd
t = time.perf_counter()
with open(os.path.join(work, "last.log"), "w") as log:
    rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
wall = time.perf_counter() - t
rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
if cmd[0] == "/usr/bin/time":
    try:
        rss = int(open(rss_file).read().split()[-1])
    except Exception:
        pass
print("%.4f %d" % (wall, rss))
sys.exit(rc)
PY
}

vertices_of() { # vertex count of an OFF file
  awk 'NR==1 && $1=="OFF" && NF>1 {print $2; exit} NR==1 {next} /^[ \t]*(#|$)/ {next} {print $1; exit}' "$1"
}

# ---- inputs
prepare() {
  local c="$1"
  case "$c" in
    ellipsoid) [ -f "$WORK/ellipsoid.off" ] || "$TOOLS" write-input ellipsoid "$WORK/ellipsoid.off" "$WORK/ellipsoid.tensor" > /dev/null
               N=8000; ANISOTROPY=20 ;;
    cyclide)   [ -f "$WORK/cyclide.off" ] || "$TOOLS" write-input cyclide "$WORK/cyclide.off" "$WORK/cyclide.tensor" 360 > /dev/null
               N=8000; ANISOTROPY=20 ;;
    dataset)   if [ ! -f "$WORK/dataset.off" ]; then
                 local tarball=/usr/share/doc/libcgal-dev/data.tar.gz
                 [ -f "$tarball" ] || { echo "# $tarball missing (libcgal-demo): dataset case skipped"; return 1; }
                 tar -xzf "$tarball" -C "$WORK" data/meshes/elephant.off
                 mv "$WORK/data/meshes/elephant.off" "$WORK/dataset.off"
                 "$TOOLS" write-metric "$WORK/dataset.off" "$WORK/dataset.tensor" 4
               fi
               N=4000; ANISOTROPY=1 ;;
    *) echo "run_peers.sh: unknown case '$c'" >&2; exit 2 ;;
  esac
}

# mmgs: .mesh input and a .sol metric scaled so that mmgs gives about N vertices
prepare_mmgs() {
  local c="$1" in="$WORK/$1.off"
  [ -f "$WORK/$c.sol" ] && return 0
  "$TOOLPY" "$TOOLDIR/meshconv.py" "$in" "$WORK/$c.mesh" > /dev/null
  "$TOOLPY" "$TOOLDIR/tensor_to_sol.py" "$in" "$WORK/$c.tensor" "$WORK/$c.sol" "$N" > /dev/null
  "$MMGS" -in "$WORK/$c.mesh" -sol "$WORK/$c.sol" -out "$WORK/mmgs_$c.mesh" -hausd 1 > /dev/null 2>&1 || return 1
  "$TOOLPY" "$TOOLDIR/meshconv.py" "$WORK/mmgs_$c.mesh" "$WORK/mmgs_$c.off" > /dev/null
  local got; got="$(vertices_of "$WORK/mmgs_$c.off")"
  local corr; corr="$(python3 -c "print($N / max(1, $got))")"
  "$TOOLPY" "$TOOLDIR/tensor_to_sol.py" "$in" "$WORK/$c.tensor" "$WORK/$c.sol" "$N" --corr "$corr" > /dev/null
}

median() { python3 -c "import statistics,sys; print('%.3f' % statistics.median(float(x) for x in sys.argv[1:]))" "$@"; }
largest() { python3 -c "import sys; print(max(int(x) for x in sys.argv[1:]))" "$@"; }

printf "%-10s %-10s %7s %9s %8s  %6s %6s %7s %7s %7s\n" case program vertices "wall(s)" "peak_MB" G_min G_avg th_min th_avg "%<30"
for c in $CASES; do
  prepare "$c" || continue
  programs="ours"
  [ $have_vorpalite = 1 ] && programs="$programs vorpalite"
  if [ $have_mmgs = 1 ]; then
    if prepare_mmgs "$c"; then programs="$programs mmgs"; else echo "# mmgs failed on $c: skipped"; fi
  fi
  declare -A walls=() rss=()
  for r in $(seq 1 "$RUNS"); do
    for p in $programs; do
      out="$WORK/${p}_$c.off"
      case "$p" in
        ours) cmd=("$PROGRAM" "$WORK/$c.off" --metric "file:$WORK/$c.tensor" -n "$N" -o "$out"
                   --report "$WORK/ours_$c.json" --quiet) ;;
        vorpalite) cmd=(env "LD_LIBRARY_PATH=$VORPALITE_LIB" "$VORPALITE" "$WORK/$c.off" "$out"
                        "pts=$N" "remesh:anisotropy=$ANISOTROPY") ;;
        mmgs) cmd=("$MMGS" -in "$WORK/$c.mesh" -sol "$WORK/$c.sol" -out "$WORK/mmgs_$c.mesh" -hausd 1) ;;
      esac
      if ! res="$(run_timed "${cmd[@]}")"; then
        echo "# $p failed on $c (run $r): $(tail -1 "$WORK/last.log")"; continue
      fi
      walls[$p]="${walls[$p]:-} ${res% *}"
      rss[$p]="${rss[$p]:-} ${res#* }"
    done
  done
  for p in $programs; do
    [ -n "${walls[$p]:-}" ] || continue
    out="$WORK/${p}_$c.off"
    [ "$p" = mmgs ] && "$TOOLPY" "$TOOLDIR/meshconv.py" "$WORK/mmgs_$c.mesh" "$out" > /dev/null
    q="$("$TOOLS" measure "$out" "$WORK/$c.off" "$WORK/$c.tensor" 2> "$WORK/measure.log")" \
      || q="measure failed: $(tail -1 "$WORK/measure.log")"
    # vertices V faces F G_min a G_avg b theta_min c theta_avg d pct_below_30 e G_area_std f
    read -r _ nv _ _ _ gmin _ gavg _ tmin _ tavg _ pct _ <<< "$q"
    printf "%-10s %-10s %7s %9s %8s  %6s %6s %7s %7s %7s\n" "$c" "$p" "$nv" \
      "$(median ${walls[$p]})" "$(( $(largest ${rss[$p]}) / 1024 ))" "$gmin" "$gavg" "$tmin" "$tavg" "$pct"
  done
  unset walls rss
done
