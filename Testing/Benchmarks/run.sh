#!/usr/bin/env bash
# Builds and runs TFD's benchmarks; the figures in docs/benchmarks.md come from this command.
#   Testing/Benchmarks/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=1024]
# runs the field-evaluation, topology, editing, stroke-field, stroke-segmentation, library and
# IBFV benchmarks, each ending with its peer/ours table.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DTFD_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$root/build" -j 2 --target tfdBenchFieldEvaluation tfdBenchTopology tfdBenchEditing \
  tfdBenchStrokeFields tfdBenchStrokeSegmentation tfdBenchLibraries tfdBenchIBFV
for program in tfdBenchFieldEvaluation tfdBenchTopology tfdBenchEditing tfdBenchStrokeFields \
  tfdBenchStrokeSegmentation tfdBenchLibraries; do
  "$root/build/bin/$program" "$@"
done
# The IBFV mapper renders: through Xvfb where there is no display.
if [ -n "${DISPLAY:-}" ]; then
  "$root/build/bin/tfdBenchIBFV" "$@"
else
  xvfb-run -a "$root/build/bin/tfdBenchIBFV" "$@"
fi
