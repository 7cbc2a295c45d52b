#!/usr/bin/env bash
# Set-up, build and test driver for Anisotropic_particle_remeshing (Debian 12).
#
#   bash scripts/setup.sh [--with-doc]           install the Debian packages the build needs
#   bash scripts/setup.sh [--with-doc] build     ... then configure Release into ./build and build
#   bash scripts/setup.sh [--with-doc] test      ... then build and run the test suite
#   bash scripts/setup.sh doc                    install doxygen too, configure ./build and
#                                                build the documentation only (build/doc/html)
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
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
readonly ROOT
readonly PACKAGES=(cmake g++ make libcgal-dev libeigen3-dev libtbb-dev libboost-dev
                   libboost-program-options-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev
                   python3 libcgal-demo)
readonly DOC_PACKAGES=(doxygen)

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

WITH_DOC=0
MODE=deps
for arg in "$@"; do
  case "$arg" in
    --with-doc) WITH_DOC=1 ;;
    deps|build|test) MODE="$arg" ;;
    doc) MODE=doc; WITH_DOC=1 ;;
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
  test) build; run_tests; test_cgal6 ;;
esac
