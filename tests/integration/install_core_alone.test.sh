#!/usr/bin/env bash
# The control core builds and installs alone (issue 15, items 1 and 16): the project configured
# with every optional module off (io, report, video, and the tool, tests, Python that need
# them), with the packages only those modules use made unfindable, builds and installs; a
# consumer of `find_package(cbfstl COMPONENTS control)` and the examples (examples/, which need
# control, stl and sim) build against that install with the same packages unfindable, link no
# STL code into the control consumer, and run.
# Arguments: BUILD_DIR SOURCE_DIR (the build whose compiler, flags and ccache it reuses).
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
compiler=$(cache CMAKE_CXX_COMPILER)
launcher=$(cache CMAKE_CXX_COMPILER_LAUNCHER)
# ccache even where BUILD_DIR has none: a second run of the test then compiles nothing.
[ -z "$launcher" ] && command -v ccache >/dev/null && launcher=ccache
sanitize=$(cache CBFSTL_SANITIZE)
flags=""
[ -n "$sanitize" ] && flags="-fsanitize=${sanitize//;/,}"
# What only io, report, video, the tool and the tests use: found, it would be a dependency.
unfindable=()
for package in yaml-cpp nlohmann_json fmt CLI11 GTest PkgConfig Threads Python3 pybind11; do
  unfindable+=("-DCMAKE_DISABLE_FIND_PACKAGE_$package=ON")
done

# The same compiler, build type, warnings and sanitizers as BUILD_DIR, so that ccache finds the
# objects of that build's core.
cmake -S "$source" -B "$work/core" -G Ninja -DCMAKE_BUILD_TYPE="$(cache CMAKE_BUILD_TYPE)" \
  -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" \
  -DCBFSTL_SANITIZE="$sanitize" -DCBFSTL_WERROR="$(cache CBFSTL_WERROR)" \
  -DCBFSTL_BUILD_IO=OFF -DCBFSTL_BUILD_EXAMPLES=OFF "${unfindable[@]}" >"$work/configure.txt" 2>&1 ||
  { cat "$work/configure.txt"; fail "configure with the optional modules off"; }
grep -q node_modules "$work/core/build.ninja" && fail "the core build refers to web/node_modules"
cmake --build "$work/core" >"$work/build.txt" 2>&1 || { tail -30 "$work/build.txt"; fail "build"; }
cmake --install "$work/core" --prefix "$work/prefix" >/dev/null

# The install holds the Eigen-only modules and nothing of io, report or video.
for module in model qp stl cbf control sim; do
  [ -f "$work/prefix/lib/libcbfstl_$module.a" ] || fail "libcbfstl_$module.a not installed"
done
installed_io=$(find "$work/prefix/lib" -name 'libcbfstl_io*.a' | head -1)
[ -z "$installed_io" ] || fail "$installed_io installed"
for module in io report video; do
  [ ! -e "$work/prefix/lib/libcbfstl_$module.a" ] || fail "libcbfstl_$module.a installed"
  [ ! -e "$work/prefix/include/cbfstl/$module" ] || fail "include/cbfstl/$module installed"
done

consumer() {  # consumer NAME SOURCE_DIR: configure and build a project against the install
  cmake -S "$2" -B "$work/$1" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DCMAKE_PREFIX_PATH="$work/prefix" "${unfindable[@]}" >"$work/$1.txt" 2>&1 ||
    { cat "$work/$1.txt"; fail "configure $1 against the core install"; }
  cmake --build "$work/$1" >>"$work/$1.txt" 2>&1 || { tail -30 "$work/$1.txt"; fail "build $1"; }
}

consumer control "$source/tests/consumer_control"
# A component that is not installed is an error of find_package, not of the link.
mkdir -p "$work/wants-io"
printf '%s\n' 'cmake_minimum_required(VERSION 3.25)' 'project(wants_io LANGUAGES NONE)' \
  'find_package(cbfstl 0.1 REQUIRED COMPONENTS control io)' >"$work/wants-io/CMakeLists.txt"
if cmake -S "$work/wants-io" -B "$work/wants-io/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  >"$work/wants-io.txt" 2>&1; then
  fail "find_package(cbfstl COMPONENTS io) succeeded against an install without io"
fi
grep -q "component(s) io not installed here" "$work/wants-io.txt" ||
  { cat "$work/wants-io.txt"; fail "the error does not name the missing component"; }
link=$(ninja -C "$work/control" -t commands control_consumer | tail -1)
case "$link" in *libcbfstl_control.a*) ;; *) fail "the consumer does not link cbfstl::control: $link" ;; esac
case "$link" in *libcbfstl_stl.a* | *libcbfstl_sim.a*) fail "cbfstl::control links stl or sim: $link" ;; esac
output=$("$work/control/control_consumer") || fail "control_consumer: $output"
echo "$output"
[ "$output" = "cbfstl 0.1.0 control: solved" ] || fail "unexpected output: $output"

consumer examples "$source/examples"
ctest --test-dir "$work/examples" --output-on-failure >"$work/examples-run.txt" 2>&1 ||
  { cat "$work/examples-run.txt"; fail "the examples built against the core install"; }
count=$(ls "$source"/examples/[0-9][0-9]_*.cpp | wc -l)
grep -q "100% tests passed, 0 tests failed out of $count" "$work/examples-run.txt" ||
  { cat "$work/examples-run.txt"; fail "not all $count examples ran"; }
echo "control consumer and $count examples built against the core install"
