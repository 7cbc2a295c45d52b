#!/usr/bin/env bash
# Set-up, build and test driver for Anisotropic_particle_remeshing (Debian 12).
#
#   bash scripts/setup.sh [--with-doc]           install the Debian packages the build needs
#   bash scripts/setup.sh [--with-doc] build     ... then configure Release into ./build and build
#   bash scripts/setup.sh [--with-doc] test      ... then build and run the test suite
#   bash scripts/setup.sh doc                    install doxygen too, configure ./build and
#                                                build the documentation only (build/doc/html)
#   bash scripts/setup.sh sanitize               the sanitizer stages only (see below)
#   bash scripts/setup.sh fuzz                   the fuzzing stage only (see below)
#
# Missing packages are detected with dpkg-query.  As root they are installed with
# apt-get (the only network use); otherwise the exact command is printed and the script
# exits with status 1.  Nothing is printed when nothing is missing.  --with-doc adds
# doxygen and, in build/test mode, also builds the `doc` target.
#
# Environment: BUILD_DIR (default <repo>/build), JOBS (default: number of cores),
# CMAKE_ARGS (extra configure arguments, split on spaces), CTEST_TIMEOUT (seconds per
# test, default 300).
#
# CGAL 6: in test mode, when the CGAL 6.1.1 headers tarball is there
# (CGAL6_TARBALL, default <repo>/../shared/third_party/CGAL-6.1.1-headers.tar.xz), the
# unit tests are also built against those headers in a second build folder
# (<BUILD_DIR>-cgal6), with CGAL_NO_DEPRECATED_CODE (a deprecated CGAL header is an error)
# and -Werror=cpp, and run.  APR_CGAL6=auto (the default) runs it only if the tarball
# exists, APR_CGAL6=1 fails without it, APR_CGAL6=0 skips it.  Cost, measured: 13.9 CPU minutes to build the two test programs
# (17.5 min wall with -j1 on the shared, loaded 2-core machine; about 8 min with -j2 on
# an idle one), 21 s to run them.
#
# Sanitizers: in test mode, APR_SANITIZERS=auto (the default) runs two more stages in CI
# (CI=true), APR_SANITIZERS=1 runs them anywhere, APR_SANITIZERS=0 skips them; the
# `sanitize` mode runs them alone.  Each has its own build folder, -O1 without debug
# information (APR_SANITIZE in CMakeLists.txt), and builds only the `sanitizer_tests`
# target:
#   <BUILD_DIR>-asan  -DAPR_SANITIZE="address;undefined": the two unit test programs and
#                     anisotropic_remesh, one build for both; ctest runs the unit tests and
#                     test_cli.sh (not the examples, the corpus or the install test).
#   <BUILD_DIR>-tsan  -DAPR_SANITIZE=thread: test_apr_parallel (the optimizer's and the
#                     dual's tests, whose loops run on TBB) against a oneTBB built with
#                     ThreadSanitizer (Debian's libtbb is not instrumented, so ThreadSanitizer
#                     would see none of its synchronization and report every parallel loop):
#                     the source of Debian's onetbb package (APR_TBB_TARBALL, default
#                     <repo>/../shared/third_party/onetbb_<version>.orig.tar.xz, when it
#                     exists; otherwise `apt-get source` with a source list and lists folder
#                     of its own, the system's apt set-up left alone), built once into
#                     <BUILD_DIR>-tsan/tbb.  ctest runs test_apr_parallel's tests (-L thread).
#
# Fuzzing: in test mode, APR_FUZZING=auto (the default) runs a short libFuzzer stage in CI
# (CI=true), APR_FUZZING=1 anywhere, APR_FUZZING=0 skips it; the `fuzz` mode runs it
# alone.  `scripts/fuzz.sh all` with clang-14 (the packages clang-14 and libclang-rt-14-dev
# are then installed too): the three fuzz targets only, built side by side in
# <BUILD_DIR>-fuzz, then each fuzzed APR_FUZZ_MINUTES (default 0.5: 30 s) from the seed
# corpus of fuzz/seeds/ with libFuzzer's random seed APR_FUZZ_SEED (default 1: CI's 30 s
# are the start of a sequence a longer run replays, `APR_FUZZ_MINUTES=2 bash
# scripts/setup.sh fuzz` in a fresh clone; 0: a new seed each run); a crash, hang or leak
# fails the stage (findings in <BUILD_DIR>-fuzz/findings/, the stack and the input in the
# log).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
readonly ROOT
readonly PACKAGES=(cmake g++ make libcgal-dev libeigen3-dev libtbb-dev libboost-dev
                   libboost-program-options-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev
                   python3 libcgal-demo)
readonly DOC_PACKAGES=(doxygen)
readonly FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev)

usage() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"
}

die() {
  echo "setup.sh: $*" >&2
  exit 1
}

# Prints the packages of "$@" that dpkg does not report as installed.
missing_packages() {
  local p status
  for p in "$@"; do
    status="$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)"
    [ "$status" = "installed" ] || echo "$p"
  done
}

install_packages() {
  local wanted=("${PACKAGES[@]}")
  [ "$WITH_DOC" = 1 ] && wanted+=("${DOC_PACKAGES[@]}")
  if fuzzing_selected; then wanted+=("${FUZZ_PACKAGES[@]}"); fi
  if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "setup.sh: dpkg-query not found (not Debian?); make sure these are installed:" \
         "${wanted[*]}" >&2
    return 0
  fi
  local missing
  mapfile -t missing < <(missing_packages "${wanted[@]}")
  [ "${#missing[@]}" -eq 0 ] && return 0

  local cmd="apt-get install -y --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing packages: ${missing[*]}" >&2
    if command -v sudo >/dev/null 2>&1; then
      echo "Install them with:" >&2
      echo "  sudo apt-get update && sudo $cmd" >&2
    else
      echo "Install them as root with:" >&2
      echo "  apt-get update && $cmd" >&2
    fi
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  mapfile -t missing < <(missing_packages "${wanted[@]}")
  [ "${#missing[@]}" -eq 0 ] || die "still missing after apt-get: ${missing[*]}"
}

configure() {
  local extra=()
  # shellcheck disable=SC2206  # CMAKE_ARGS is a space-separated list by design
  [ -n "${CMAKE_ARGS:-}" ] && extra=(${CMAKE_ARGS})
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${extra[@]}"
}

build_doc() {
  configure
  cmake --build "$BUILD_DIR" --target doc
  echo "setup.sh: the documentation is in $BUILD_DIR/doc/html/index.html" >&2
}

build() {
  configure
  cmake --build "$BUILD_DIR" -j "$JOBS"
  if [ "$WITH_DOC" = 1 ]; then
    cmake --build "$BUILD_DIR" --target doc
  fi
}

run_tests() {
  # --no-tests=error: an empty test list (e.g. BUILD_TESTING switched off) is a failure.
  ctest --test-dir "$BUILD_DIR" --output-on-failure --no-tests=error \
        -j "$JOBS" --timeout "$CTEST_TIMEOUT"
}

# The unit tests against the CGAL 6.1.1 headers (see the header of this file).
test_cgal6() {
  local tarball="${CGAL6_TARBALL:-$ROOT/../shared/third_party/CGAL-6.1.1-headers.tar.xz}"
  case "${APR_CGAL6:-auto}" in
    0) return 0 ;;
    auto) [ -f "$tarball" ] || { echo "setup.sh: no $tarball: CGAL 6 stage skipped" >&2; return 0; } ;;
    1) [ -f "$tarball" ] || die "APR_CGAL6=1 but there is no $tarball" ;;
    *) die "APR_CGAL6 must be 0, 1 or auto, got '${APR_CGAL6}'" ;;
  esac
  local dir="$BUILD_DIR-cgal6"
  mkdir -p "$dir/cgal"
  [ -f "$dir/cgal/CGAL-6.1.1/CGALConfig.cmake" ] || tar xJf "$tarball" -C "$dir/cgal"
  local started=$SECONDS
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$dir/cgal/CGAL-6.1.1" \
        -DAPR_BUILD_EXAMPLES=OFF -DAPR_BUILD_BENCHMARKS=OFF \
        -DCMAKE_CXX_FLAGS="-DCGAL_NO_DEPRECATED_CODE -Werror=cpp"
  cmake --build "$dir" -j "$JOBS" --target test_apr_core test_apr_mesh
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$JOBS" \
        --timeout "$CTEST_TIMEOUT" -E '^install_and_find_package$'
  echo "setup.sh: CGAL 6.1.1 stage: $((SECONDS - started)) s" >&2
}

# The sanitizer stages (see the header of this file).
test_sanitizers() {
  case "${APR_SANITIZERS:-auto}" in
    0) return 0 ;;
    auto) [ "${CI:-}" = true ] || { echo "setup.sh: not in CI: sanitizer stages skipped (APR_SANITIZERS=1 runs them)" >&2; return 0; } ;;
    1) ;;
    *) die "APR_SANITIZERS must be 0, 1 or auto, got '${APR_SANITIZERS}'" ;;
  esac
  local started=$SECONDS
  sanitized_build "$BUILD_DIR-asan" "address;undefined"
  # AddressSanitizer's leak checker is on (the default); an undefined behaviour aborts
  # (-fno-sanitize-recover), with its stack
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}" \
    ctest --test-dir "$BUILD_DIR-asan" --output-on-failure --no-tests=error -j "$JOBS" \
          --timeout "$CTEST_TIMEOUT" -LE '^(examples|corpus|install)$'
  echo "setup.sh: AddressSanitizer + UndefinedBehaviorSanitizer stage: $((SECONDS - started)) s" >&2

  started=$SECONDS
  local dir="$BUILD_DIR-tsan"
  tsan_tbb "$dir"
  sanitized_build "$dir" thread -DAPR_BUILD_EXAMPLES=OFF -DTBB_DIR="$dir/tbb/lib/cmake/TBB"
  TSAN_OPTIONS="${TSAN_OPTIONS:-second_deadlock_stack=1}" \
    ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$JOBS" \
          --timeout "$CTEST_TIMEOUT" -L '^thread$'
  echo "setup.sh: ThreadSanitizer stage: $((SECONDS - started)) s" >&2
}

# Whether the fuzzing stage runs (see the header of this file).
fuzzing_selected() {
  case "$MODE" in
    fuzz) return 0 ;;
    test) ;;
    *) return 1 ;;
  esac
  case "${APR_FUZZING:-auto}" in
    0) return 1 ;;
    auto) [ "${CI:-}" = true ] ;;
    1) return 0 ;;
    *) die "APR_FUZZING must be 0, 1 or auto, got '${APR_FUZZING}'" ;;
  esac
}

# The fuzzing stage (see the header of this file).
test_fuzz() {
  if ! fuzzing_selected; then
    [ "${APR_FUZZING:-auto}" = auto ] && echo "setup.sh: not in CI: fuzzing stage skipped (APR_FUZZING=1 runs it)" >&2
    return 0
  fi
  local started=$SECONDS
  # fuzz.sh takes clang++-14 when CXX is empty
  CXX="" FUZZ_DIR="$BUILD_DIR-fuzz" JOBS="$JOBS" FUZZ_ARGS="-seed=${APR_FUZZ_SEED:-1} ${FUZZ_ARGS:-}" \
    bash "$ROOT/scripts/fuzz.sh" all "${APR_FUZZ_MINUTES:-0.5}"
  echo "setup.sh: fuzzing stage: $((SECONDS - started)) s" >&2
}

# sanitized_build DIR SANITIZERS [CMAKE_ARGS...]: configures DIR with APR_SANITIZE and
# builds the sanitizer_tests target only.
sanitized_build() {
  local dir="$1" sanitize="$2"
  shift 2
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DAPR_SANITIZE="$sanitize" \
        -DAPR_BUILD_BENCHMARKS=OFF "$@"
  cmake --build "$dir" -j "$JOBS" --target sanitizer_tests
}

# tsan_tbb DIR: oneTBB (the version of the installed libtbb-dev) built with
# ThreadSanitizer into DIR/tbb, once.
tsan_tbb() {
  local dir="$1" src="$1/tbb-src"
  [ -f "$dir/tbb/lib/cmake/TBB/TBBConfig.cmake" ] && return 0
  local package version
  package="$(dpkg-query -W -f='${source:Package}' libtbb-dev)"
  version="$(dpkg-query -W -f='${source:Version}' libtbb-dev)"
  local upstream="${version#*:}"
  upstream="${upstream%-*}"
  rm -rf "$src"
  mkdir -p "$src"
  local tarball="${APR_TBB_TARBALL:-$ROOT/../shared/third_party/${package}_${upstream}.orig.tar.xz}"
  if [ -f "$tarball" ]; then
    tar xf "$tarball" -C "$src"
  else
    fetch_source "$src" "$package" "$version" "$upstream"
  fi
  local tree
  tree="$(find "$src" -mindepth 2 -maxdepth 2 -name CMakeLists.txt -printf '%h\n' | head -n 1)"
  [ -n "$tree" ] || die "ThreadSanitizer stage: no CMakeLists.txt in the $package source"
  cmake -S "$tree" -B "$src/build" -DCMAKE_BUILD_TYPE=Release -DTBB_SANITIZE=thread \
        -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DCMAKE_INSTALL_PREFIX="$dir/tbb" \
        -DCMAKE_INSTALL_LIBDIR=lib > "$src/configure.log"
  # its warnings too (-Wtsan: ThreadSanitizer does not model the fences of its sleep and
  # wake-up code) go to the log
  cmake --build "$src/build" -j "$JOBS" > "$src/build.log" 2>&1 || { tail -n 30 "$src/build.log" >&2; exit 1; }
  cmake --install "$src/build" > /dev/null
}

# fetch_source DIR PACKAGE VERSION UPSTREAM: the upstream source of Debian's PACKAGE=VERSION
# unpacked into DIR, by apt-get source with the system's sources as deb-src and a lists
# folder of its own (the system's apt set-up is left alone).
fetch_source() {
  local src="$1" package="$2" version="$3" upstream="$4"
  command -v apt-get > /dev/null 2>&1 || die "ThreadSanitizer stage: apt-get is needed to fetch the $package source"
  mkdir -p "$src/apt/lists/partial" "$src/apt/sources.list.d"
  : > "$src/apt/sources.list"
  # the system's binary sources, as source sources
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && sed 's/^Types:.*/Types: deb-src/' "$f" > "$src/apt/sources.list.d/${f##*/}"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && sed -n 's/^deb /deb-src /p' "$f" >> "$src/apt/sources.list"
  done
  local apt=(apt-get -q -o Dir::Etc::SourceList="$src/apt/sources.list"
             -o Dir::Etc::SourceParts="$src/apt/sources.list.d" -o Dir::State::Lists="$src/apt/lists")
  "${apt[@]}" update > "$src/apt/update.log" 2>&1 || cat "$src/apt/update.log" >&2
  (cd "$src" && "${apt[@]}" source --download-only "$package=$version") > "$src/apt/source.log" 2>&1 \
    || { cat "$src/apt/source.log" >&2; die "ThreadSanitizer stage: apt-get source $package=$version failed"; }
  local orig=("$src/${package}_${upstream}".orig.tar.*)
  [ -f "${orig[0]}" ] || die "ThreadSanitizer stage: no ${package}_${upstream}.orig.tar.* in $src"
  tar xf "${orig[0]}" -C "$src"
}

WITH_DOC=0
MODE=deps
for arg in "$@"; do
  case "$arg" in
    --with-doc) WITH_DOC=1 ;;
    deps|build|test) MODE="$arg" ;;
    doc) MODE=doc; WITH_DOC=1 ;;
    sanitize) MODE=sanitize ;;
    fuzz) MODE=fuzz ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument '$arg'" ;;
  esac
done

BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
CTEST_TIMEOUT="${CTEST_TIMEOUT:-300}"

install_packages
case "$MODE" in
  deps) ;;
  build) build ;;
  doc) build_doc ;;
  test) build; run_tests; test_cgal6; test_sanitizers; test_fuzz ;;
  sanitize) APR_SANITIZERS=1 test_sanitizers ;;
  fuzz) test_fuzz ;;
esac
