#!/usr/bin/env bash
# Fuzzes one reader of the package with libFuzzer (clang, AddressSanitizer with leak
# detection, UndefinedBehaviorSanitizer) for a given time.
#
#   bash scripts/fuzz.sh TARGET MINUTES
#
# TARGET: mesh_reader (read_input_mesh(): OFF, OBJ, PLY, STL, TS, Medit .mesh),
# metric_reader (read_metric_file_for_mesh(): tensor files and .sol), command_line
# (the program's option parser); the fuzz_ prefix may be given; all: the three, built
# side by side (target fuzz_targets, JOBS of them at once), then fuzzed one after the
# other for MINUTES each (what CI runs, 0.5 each: scripts/setup.sh).  MINUTES may be a
# fraction (0.5: 30 s).  It configures the build folder with clang if needed (only
# the fuzz targets: no example, test or benchmark), builds the target niced with
# JOBS jobs (default 1), makes the seed corpus from fuzz/seeds/TARGET/ (the small test
# inputs of test_cli.sh and of CGAL's data set; for the readers the first byte of an
# input chooses the format, see fuzz/fuzz_*.cpp), and runs libFuzzer with
# -max_total_time, -timeout (a run longer than TIMEOUT seconds, default 10, is a hang)
# and leak detection.  The corpus grows in FUZZ_DIR/corpus/TARGET and is kept from run
# to run; findings (crash-*, timeout-*, leak-*, oom-*) land in FUZZ_DIR/findings/TARGET/.
# At the end it prints the corpus size and the executions per second, and exits with
# libFuzzer's status (0: nothing found; with all, the first non-zero one, after running
# the three).  Replay a finding with
#   FUZZ_DIR/fuzz_TARGET FILE
#
# Environment: FUZZ_DIR (default <repo>/build-fuzz), CXX (default clang++-14, else
# clang++), JOBS (default 1), TIMEOUT (default 10), FUZZ_ARGS (more libFuzzer flags).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; }
die() { echo "fuzz.sh: $*" >&2; exit 2; }

[ $# -eq 2 ] || { usage >&2; exit 2; }
TARGET="${1#fuzz_}"
MINUTES="$2"
case "$TARGET" in
  mesh_reader|metric_reader|command_line) TARGETS=("$TARGET"); BUILD_TARGET="fuzz_$TARGET" ;;
  all) TARGETS=(mesh_reader metric_reader command_line); BUILD_TARGET=fuzz_targets ;;
  *) die "unknown target '$1' (mesh_reader, metric_reader, command_line or all)" ;;
esac
SECONDS_TOTAL="$(awk -v m="$MINUTES" 'BEGIN { if(m !~ /^[0-9]*\.?[0-9]+$/ || m <= 0) exit 1; s = int(m * 60 + 0.5); print (s < 1 ? 1 : s) }')" \
  || die "MINUTES must be a positive number, got '$MINUTES'"

FUZZ_DIR="${FUZZ_DIR:-$ROOT/build-fuzz}"
JOBS="${JOBS:-1}"
TIMEOUT="${TIMEOUT:-10}"
if [ -z "${CXX:-}" ]; then
  CXX="$(command -v clang++-14 || command -v clang++ || true)"
  [ -n "$CXX" ] || die "clang++ not found (Debian: apt-get install clang-14 libclang-rt-14-dev)"
fi

# ---- build
if [ ! -f "$FUZZ_DIR/CMakeCache.txt" ]; then
  # the log inside the build folder: nothing lands next to it (CI's is <repo>/build-fuzz)
  mkdir -p "$FUZZ_DIR"
  cmake -S "$ROOT" -B "$FUZZ_DIR" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" \
        -DAPR_FUZZ=ON -DAPR_USE_TBB=OFF -DAPR_BUILD_EXAMPLES=OFF -DAPR_BUILD_BENCHMARKS=OFF \
        -DBUILD_TESTING=OFF > "$FUZZ_DIR/configure.log" 2>&1 \
    || { cat "$FUZZ_DIR/configure.log" >&2; die "configuration failed"; }
fi
build_started=$SECONDS
nice -n 19 cmake --build "$FUZZ_DIR" -j "$JOBS" --target "$BUILD_TARGET"
echo "fuzz.sh: $BUILD_TARGET built in $((SECONDS - build_started)) s" >&2

# fuzz TARGET: seeds, one libFuzzer run and its summary; returns libFuzzer's status
fuzz() {
  local TARGET="$1"

  # ---- seed corpus: fuzz/seeds/TARGET, with the format byte in front for the readers
  seeds="$FUZZ_DIR/seeds/$TARGET"
  rm -rf "$seeds"
  mkdir -p "$seeds" "$FUZZ_DIR/corpus/$TARGET" "$FUZZ_DIR/findings/$TARGET"
  for f in "$ROOT/fuzz/seeds/$TARGET"/*; do
    name="$(basename "$f")"
    lower="$(printf '%s' "$name" | tr 'A-Z' 'a-z')"
    case "$TARGET" in
      mesh_reader)
        case "$lower" in
          *.off) b=0 ;; *.obj) b=1 ;; *.ply) b=2 ;; *.stl) b=3 ;; *.ts) b=4 ;; *.mesh) b=5 ;;
          *) die "seed $name: unknown mesh extension" ;;
        esac ;;
      metric_reader)
        case "$lower" in
          square_*) b=0 ;; octahedron_*) b=2 ;; bowtie_*) b=4 ;;
          *) die "seed $name: the name must start with square_, octahedron_ or bowtie_" ;;
        esac
        case "$lower" in *.sol) b=$((b + 1)) ;; esac ;;
      command_line) b="" ;;
    esac
    { printf '%s' "$b"; cat "$f"; } > "$seeds/$name"
  done

  # ---- fuzz
  log="$FUZZ_DIR/findings/$TARGET/last_run.log"
  status=0
  (
    cd "$FUZZ_DIR/findings/$TARGET"
    # shellcheck disable=SC2086  # FUZZ_ARGS is a list of flags
    ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}" UBSAN_OPTIONS="print_stacktrace=1:${UBSAN_OPTIONS:-}" \
    nice -n 19 "$FUZZ_DIR/fuzz/fuzz_$TARGET" -max_total_time="$SECONDS_TOTAL" -timeout="$TIMEOUT" \
      -detect_leaks=1 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$FUZZ_DIR/findings/$TARGET/" ${FUZZ_ARGS:-} \
      "$FUZZ_DIR/corpus/$TARGET" "$seeds"
  ) > "$log" 2>&1 || status=$?

  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  secs="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -n 1)"
  files="$(find "$FUZZ_DIR/corpus/$TARGET" -type f | wc -l)"
  bytes="$(find "$FUZZ_DIR/corpus/$TARGET" -type f -printf '%s\n' | awk '{ s += $1 } END { print s + 0 }')"
  cov="$(grep -E '^#[0-9]+' "$log" | tail -n 1 | sed -n 's/.* cov: \([0-9]*\) ft: \([0-9]*\).*/cov \1, ft \2/p')"
  echo "fuzz_$TARGET: ${runs:-?} runs in ${secs:-?} s ($(awk -v r="${runs:-0}" -v s="${secs:-0}" 'BEGIN { printf (s > 0 ? "%.0f" : "?"), (s > 0 ? r / s : 0) }') exec/s), corpus $files files ($bytes bytes), ${cov:-cov ?}"
  if [ "$status" -ne 0 ]; then
    echo "fuzz.sh: libFuzzer exited with $status: findings in $FUZZ_DIR/findings/$TARGET/ (log: $log)" >&2
    grep -E '^(==[0-9]+==ERROR|SUMMARY|fuzz: invariant|.*runtime error)' "$log" | head -n 5 >&2 || true
    # what a CI log must carry to replay the finding elsewhere: the stack and the input
    grep -E '^ +#[0-9]+ ' "$log" | head -n 25 >&2 || true
    for f in "$FUZZ_DIR/findings/$TARGET"/{crash,timeout,leak,oom,slow-unit}-*; do
      [ -f "$f" ] || continue
      echo "fuzz.sh: finding $(basename "$f") ($(wc -c < "$f") bytes; replay: base64 -d > FILE, then fuzz_$TARGET FILE):" >&2
      if [ "$(wc -c < "$f")" -le 16384 ]; then base64 -w 100 "$f" >&2; else echo "(larger than 16 KB: not printed)" >&2; fi
    done
  fi
  return "$status"
}

overall=0
for t in "${TARGETS[@]}"; do
  rc=0
  fuzz "$t" || rc=$?
  [ "$overall" -ne 0 ] || overall=$rc
done
exit "$overall"
