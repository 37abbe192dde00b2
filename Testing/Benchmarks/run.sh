#!/usr/bin/env bash
# Builds and runs TFD's benchmarks; the figures in docs/benchmarks.md come from this command.
#   Testing/Benchmarks/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=1024]
# runs the field-evaluation, topology, editing, stroke-field, stroke-segmentation, library,
# painterly and IBFV benchmarks, each ending with its peer/ours table, then the whole tfd field and tfd topology
# processes against their maths (field_files.py: a few minutes, about 3 GB in a temporary
# directory at a time; TFD_BEFORE=path/to/an/older/tfd times that build beside them).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DTFD_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$root/build" -j 2 --target tfdBenchFieldEvaluation tfdBenchTopology tfdBenchEditing \
  tfdBenchStrokeFields tfdBenchStrokeSegmentation tfdBenchLibraries tfdBenchIBFV tfdBenchFieldFiles \
  tfdBenchPainterly tfd
for program in tfdBenchFieldEvaluation tfdBenchTopology tfdBenchEditing tfdBenchStrokeFields \
  tfdBenchStrokeSegmentation tfdBenchLibraries tfdBenchPainterly; do
  "$root/build/bin/$program" "$@"
done
# The IBFV mapper renders: through Xvfb where there is no display.
if [ -n "${DISPLAY:-}" ]; then
  "$root/build/bin/tfdBenchIBFV" "$@"
else
  xvfb-run -a "$root/build/bin/tfdBenchIBFV" "$@"
fi
# Whole processes and files: Google Benchmark flags do not apply.
/usr/bin/python3 "$root/Testing/Benchmarks/field_files.py" --build "$root/build" \
  ${TFD_BEFORE:+--before "$TFD_BEFORE"}
