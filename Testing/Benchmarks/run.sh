#!/usr/bin/env bash
# Builds and runs TFD's benchmarks; the figures in docs/benchmarks.md come from this command.
#   Testing/Benchmarks/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=1024]
# runs the field-evaluation, topology, editing, stroke-field, stroke-segmentation, library,
# curvature, surface-design and remeshing (where CMake found CGAL), surface tracing and
# hatching (where CMake found CGAL's data set), painterly and IBFV benchmarks and
# tfd-designer's drag, each ending with its peer/ours table, then the whole tfd field and tfd
# topology processes against their maths (field_files.py: a few minutes, about 3 GB in a
# temporary directory at a time; TFD_BEFORE=path/to/an/older/tfd times that build beside them).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DTFD_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$root/build" -j 2 --target tfdBenchFieldEvaluation tfdBenchTopology tfdBenchEditing \
  tfdBenchStrokeFields tfdBenchStrokeSegmentation tfdBenchLibraries tfdBenchIBFV tfdBenchFieldFiles \
  tfdBenchSurfaceTopology tfdBenchPainterly tfd tfdBenchDesigner tfdBenchPicture
for program in tfdBenchFieldEvaluation tfdBenchTopology tfdBenchEditing tfdBenchStrokeFields \
  tfdBenchStrokeSegmentation tfdBenchLibraries tfdBenchSurfaceTopology tfdBenchPainterly; do
  "$root/build/bin/$program" "$@"
done
# The curvature tensor's peer is CGAL's (header-only): built only where CMake found CGAL.
if cmake --build "$root/build" --target help | grep -q tfdBenchCurvature; then
  cmake --build "$root/build" -j 2 --target tfdBenchCurvature
  "$root/build/bin/tfdBenchCurvature" "$@"
fi
# Surface design against CGAL's heat method: built where CMake found CGAL and its data set.
if cmake --build "$root/build" --target help | grep -q tfdBenchSurfaceDesign; then
  cmake --build "$root/build" -j 2 --target tfdBenchSurfaceDesign
  "$root/build/bin/tfdBenchSurfaceDesign" "$@"
fi
# Remeshing against CGAL's isotropic remeshing: built where CMake found CGAL and its data set.
if cmake --build "$root/build" --target help | grep -q tfdBenchRemeshing; then
  cmake --build "$root/build" -j 2 --target tfdBenchRemeshing
  "$root/build/bin/tfdBenchRemeshing" "$@"
fi
# Tracing on a surface against vtkStreamTracer, and hatching: where CMake found CGAL's data set.
if cmake --build "$root/build" --target help | grep -q tfdBenchSurfaceTracing; then
  cmake --build "$root/build" -j 2 --target tfdBenchSurfaceTracing
  "$root/build/bin/tfdBenchSurfaceTracing" "$@"
fi
# The IBFV mapper renders: through Xvfb where there is no display.
# tfd-designer's window (a 24-bit screen, Qt on xcb) and tfd render's picture likewise.
if cmake --build "$root/build" --target help | grep -q tfdBenchSurfaceIBFV; then
  cmake --build "$root/build" -j 2 --target tfdBenchSurfaceIBFV
fi
for program in tfdBenchIBFV tfdBenchSurfaceIBFV tfdBenchDesigner tfdBenchPicture; do
  [ -x "$root/build/bin/$program" ] || continue
  if [ -n "${DISPLAY:-}" ]; then
    QT_QPA_PLATFORM=xcb "$root/build/bin/$program" "$@"
  else
    QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1280x1024x24" "$root/build/bin/$program" "$@"
  fi
done
# Whole processes and files: Google Benchmark flags do not apply.
/usr/bin/python3 "$root/Testing/Benchmarks/field_files.py" --build "$root/build" \
  ${TFD_BEFORE:+--before "$TFD_BEFORE"}
