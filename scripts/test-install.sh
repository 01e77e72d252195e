#!/usr/bin/env bash
# Installs a build into a scratch prefix and builds and runs examples/ against
# the installed package only (not the build tree): the test install.examples,
# and by hand:
#
#   scripts/test-install.sh [BUILD_DIR [WORK_DIR]]
#
# WORK_DIR (default BUILD_DIR/install-test) gets prefix/ (the install) and
# examples-build/; both are made anew each run, at the same path, so that
# ccache reuses the examples' compiles. Checks, in order: the install's
# layout (no *_internal.h or test headers; no third-party header included by
# a public one; no source or build tree path in the CMake package; the data
# files); the CLI; find_package(autograsp) from the prefix alone; every
# installed header compiled in one file; the four examples built with -Werror,
# each run (exit 0, at most EXAMPLE_TIMEOUT_S seconds each) with its data from
# the prefix (AUTOGRASP_DATA_DIR). Environment: CMAKE, CXX (as the build's),
# JOBS (default 2), EXAMPLE_TIMEOUT_S (default 120).
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$src/build}" && pwd)"
work="${2:-$build/install-test}"
CMAKE="${CMAKE:-cmake}"
JOBS="${JOBS:-2}"
EXAMPLE_TIMEOUT_S="${EXAMPLE_TIMEOUT_S:-120}"
# ccache keys on paths relative to this base: a fresh checkout elsewhere
# reuses the examples' compiles too.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$src}"

fail() {
  echo "test-install.sh: FAILED: $*" >&2
  exit 1
}
step() { echo "== $* ($(( SECONDS ))s)"; }

SECONDS=0
mkdir -p "$work"
work="$(cd "$work" && pwd)"
prefix="$work/prefix"
rm -rf "$prefix" "$work/examples-build"

step "install into $prefix"
"$CMAKE" --install "$build" --prefix "$prefix" > "$work/install.log" || {
  tail -20 "$work/install.log"; fail "cmake --install"; }

step "layout"
inc="$prefix/include/autograsp"
[[ -f "$inc/common/data_root.h" && -f "$inc/perception/contour/cns_global_search.h" &&
   -f "$inc/sim/scenarios/mug_clutter_scene.h" ]] || fail "headers missing under $inc"
if found="$(find "$inc" -name '*_internal.h' -o -type d -name test | head -5)" && [[ -n "$found" ]]; then
  fail "private headers installed: $found"
fi
# Public headers need Eigen only (docs/api.md lists the exceptions: none).
if found="$(grep -rlE '#include <(opencv2?|mujoco|torch|ATen|c10|nlohmann|spdlog|tinyxml2|fcl|ompl|nlopt|GL|CLI)/' "$inc")"; then
  fail "public headers include third-party headers: $found"
fi
cmakedir="$prefix/lib/cmake/autograsp"
[[ -f "$cmakedir/autograspConfig.cmake" && -f "$cmakedir/autograspConfigVersion.cmake" &&
   -f "$cmakedir/autograsp-targets.cmake" ]] || fail "CMake package files missing in $cmakedir"
if found="$(grep -lE "AUTOGRASP_SOURCE_DIR|$src/|$build/" "$cmakedir"/*.cmake)"; then
  fail "the CMake package refers to the source or build tree: $found"
fi
data="$prefix/share/autograsp"
for f in models/robots/panda_like/robot.json models/scenes/pick_place.json models/objects/mug.obj \
         tasks/pick_place.xml data/orientation_cnn.pt data/calibration/stereo.yml \
         data/calibration/stereo_mug_head.yml data/planning/panda_like_seed1.txt; do
  [[ -f "$data/$f" ]] || fail "data file missing: $data/$f"
done

step "the installed CLI"
AUTOGRASP_DATA_DIR="$data" "$prefix/bin/autograsp" robots > "$work/robots.txt" ||
  fail "autograsp robots (see $work/robots.txt)"
grep -q panda_like "$work/robots.txt" || fail "autograsp robots does not list panda_like"

step "configure examples/ against the prefix"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
compiler=()
if [[ -n "${CXX:-}" ]]; then compiler=(-DCMAKE_CXX_COMPILER="$CXX"); fi
"$CMAKE" -S "$src/examples" -B "$work/examples-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" -DAUTOGRASP_EXAMPLES_HEADER_CHECK=ON \
  "${launcher[@]}" "${compiler[@]}" > "$work/examples-configure.log" 2>&1 || {
  tail -30 "$work/examples-configure.log"; fail "configuring examples/"; }
found_dir="$(sed -n 's/^autograsp_DIR:PATH=//p' "$work/examples-build/CMakeCache.txt")"
[[ "$found_dir" == "$cmakedir" ]] || fail "find_package(autograsp) found '$found_dir', not $cmakedir"

step "build examples/ and the header check"
"$CMAKE" --build "$work/examples-build" -j "$JOBS" > "$work/examples-build.log" 2>&1 || {
  tail -40 "$work/examples-build.log"; fail "building examples/"; }

# Run from outside the source tree, with the installed data.
cd "$work"
for example in 01_robot_ik 02_detect_mug 03_plan_path 04_pick_place; do
  step "run $example"
  start=$SECONDS
  status=0
  AUTOGRASP_DATA_DIR="$data" timeout "$EXAMPLE_TIMEOUT_S" \
    "$work/examples-build/$example" > "$work/$example.txt" 2>&1 || status=$?
  sed 's/^/    /' "$work/$example.txt"
  (( status == 0 )) || fail "$example exited $status"
  echo "    ($(( SECONDS - start )) s)"
done
step "passed"
