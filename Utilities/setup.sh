#!/usr/bin/env bash
# Sets up a Debian 12 machine for TFD, builds it, and runs the demo or the whole test suite.
#
#   Utilities/setup.sh demo   install what is missing, build, run `tfd demo` (writes tfd-demo/)
#                             (`build/bin/tfd-designer` then starts the app, docs/designer.md)
#   Utilities/setup.sh test   install what is missing, build, run every test; then again built
#                             for the baseline instruction set only under AddressSanitizer and
#                             UndefinedBehaviorSanitizer, and the core tests under
#                             ThreadSanitizer, and the ParaView plugin built and tested
#
# Builds go to build/ (build-asan/ and build-tsan/ for the sanitizer runs), with ccache and two
# jobs.
set -euo pipefail

mode=${1:-}
case "$mode" in
  demo|test) ;;
  *) echo "usage: $0 demo|test" >&2; exit 2 ;;
esac
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${TFD_JOBS:-2}
# ccache keys on paths relative to the checkout, so another clone of the project reuses them.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}

packages=(build-essential cmake ccache pkg-config
  libvtk9-dev python3-vtk9 python3-dev python3-numpy
  libeigen3-dev libopencv-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri clang libclang-rt-14-dev)
# A peer of the benchmarks, and the portability checks (an arm64 cross compiler, an emulated
# processor without AVX).
packages+=(libnanoflann-dev g++-aarch64-linux-gnu qemu-user)
# Real photographs for the tests of fields from images (scikit-image's, with SciPy for the
# reference structure tensor).
packages+=(python3-skimage python3-scipy)
# Surfaces: CGAL (header-only) as the independent implementation the surface tests compare with,
# and its data set of real meshes (bunny, genus-2 "eight", knot, ...).
packages+=(libcgal-dev libcgal-demo libgmp-dev libmpfr-dev)
# tfd-designer, the Qt app: Qt 5 and VTK's Qt widget.
packages+=(qtbase5-dev libvtk9-qt-dev)
# The ParaView plugin (docs/paraview.md): ParaView 5.11 and its own VTK, MPI for pvbatch.
# python3-paraview is never installed (it replaces python3-vtk9): the plugin's configure unpacks it.
packages+=(paraview paraview-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# An X server with a 24-bit screen for the pictures and tfd-designer's window (xvfb-run's default
# screen is 8-bit), and Qt on X through xcb.
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24")
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}

# VTK's Python bindings belong to the system interpreter, whatever python3 is first on PATH.
configure() { # build-dir, extra cmake arguments... [-- build targets...]
  local dir=$1
  shift
  local args=() targets=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do args+=("$1"); shift; done
  [ $# -gt 0 ] && shift && targets=(--target "$@")
  cmake -S "$root" -B "$dir" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    -DPython3_EXECUTABLE=/usr/bin/python3 "${args[@]}"
  cmake --build "$dir" -j "$jobs" "${targets[@]}"
}

configure "$root/build" -DCMAKE_BUILD_TYPE=Release

if [ "$mode" = demo ]; then
  cd "$root"
  "${xvfb[@]}" "$root/build/bin/tfd" demo -o tfd-demo
  echo "== open tfd-demo/field.vti in ParaView, or look at tfd-demo/field.png"
  exit 0
fi

echo "== test suite"
(cd "$root/build" && "${xvfb[@]}" ctest --output-on-failure -j "$jobs")

# The portable build (TFD_SIMD=OFF: baseline x86-64 code only) is the one the sanitizers test.
echo "== test suite, portable build, under AddressSanitizer + UndefinedBehaviorSanitizer"
configure "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTFD_SIMD=OFF \
  -DTFD_SANITIZE=address,undefined -DTFD_WRAP_PYTHON=OFF -DTFD_BUILD_BENCHMARKS=OFF
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$root/build-asan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 "${xvfb[@]}" ctest --output-on-failure -j "$jobs" -LE render
# Tests that render: the OpenGL driver keeps allocations of its own until exit, so leak checking
# is off for these; every other ASan check stays on.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 "${xvfb[@]}" ctest --output-on-failure -j "$jobs" -L render

echo "== core tests under ThreadSanitizer"
configure "$root/build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTFD_SIMD=OFF \
  -DTFD_SANITIZE=thread -DTFD_WRAP_PYTHON=OFF -DTFD_BUILD_BENCHMARKS=OFF -- tfdCoreTests tfdSurfaceTests
cd "$root/build-tsan"
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 ctest --output-on-failure -j "$jobs" -L "^(core|surface)$"

# The ParaView plugin: the same modules built against ParaView's VTK, and its tests (pvpython,
# pvbatch on 1 to 4 MPI ranks).
echo "== the ParaView plugin"
configure "$root/build-paraview" -DCMAKE_BUILD_TYPE=Release -DTFD_PARAVIEW=ON
(cd "$root/build-paraview" && "${xvfb[@]}" ctest --output-on-failure -L paraview)

# The fuzz targets, built with clang and libFuzzer, on their seeds and kept regressions
# (Utilities/fuzz.sh without --replay fuzzes; see docs/internals/fuzzing.md).
"$root/Utilities/fuzz.sh" --replay
