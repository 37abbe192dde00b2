#!/usr/bin/env bash
# Builds TFD's libFuzzer targets (Testing/Fuzz) with clang, ASan and UBSan in build-fuzz/, and runs
# each on its seeds. Any finding (crash, sanitizer report, other exception, hang, memory blow-up)
# fails the script, which prints how to reproduce it.
#
#   Utilities/fuzz.sh [--replay] [TARGET...]   targets: DesignFile StrokesFile RegionFile FieldFile
#                                              (default all)
#
# By default each target fuzzes: a fixed number of runs (20 to 40 s each here) from a fixed seed,
# or, with TFD_FUZZ_SECONDS, that long from a random seed. Which inputs a run meets still varies
# from machine to machine and run to run (the order a directory lists its seeds in, threads), so
# a run can find what the last did not. --replay, as CI runs it, only runs each seed and kept
# regression once under the same sanitizers and limits: it passes or fails the same way
# everywhere. TFD_JOBS (default 2) is how many build jobs and targets run at once. The corpus grows in
# build-fuzz/corpus/<target>/ from run to run; findings go to build-fuzz/findings/<target>/.
# docs/internals/fuzzing.md says how to keep one as a regression.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-fuzz"
jobs=${TFD_JOBS:-2}
replay=
if [ "${1:-}" = --replay ]; then
  replay=1
  shift
fi
if [ -n "$replay" ]; then
  budget() { echo "-runs=0"; } # the corpus once, nothing more
elif [ -n "${TFD_FUZZ_SECONDS:-}" ]; then
  seconds=$TFD_FUZZ_SECONDS
  budget() { echo "-max_total_time=$seconds -seed=0"; }
else
  seconds=180 # an upper bound only
  budget() { # target: runs that take 20 to 40 s here
    case $1 in
      FieldFile) echo "-runs=40000 -seed=1 -max_total_time=$seconds" ;;
      *) echo "-runs=200000 -seed=1 -max_total_time=$seconds" ;;
    esac
  }
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(DesignFile StrokesFile RegionFile FieldFile)

# Only what the targets need: no Python wrapping, benchmarks or other tests.
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DTFD_FUZZ=ON -DTFD_WRAP_PYTHON=OFF -DTFD_BUILD_BENCHMARKS=OFF -DBUILD_TESTING=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3 >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target "${targets[@]/#/tfdFuzz}"

# -timeout: an input that runs longer is a hang; -rss_limit_mb and -malloc_limit_mb: one that
# asks for more memory is a blow-up. Both are findings.
run_target() { # target
  local t=$1 corpus="$build/corpus/$1" findings="$build/findings/$1"
  if [ -n "$replay" ]; then # the seeds and regressions only, not what earlier runs added
    corpus="$build/replay/$1"
    rm -rf "$corpus"
  fi
  mkdir -p "$corpus" "$findings"
  xargs -d '\n' cp -t "$corpus" <"$build/Testing/Fuzz/$t.seeds"
  local kept="$root/Testing/Fuzz/regressions/$t"
  [ ! -d "$kept" ] || cp "$kept"/* "$corpus"/ 2>/dev/null || true
  local dict=()
  [ ! -f "$root/Testing/Fuzz/$t.dict" ] || dict=(-dict="$root/Testing/Fuzz/$t.dict")
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions="$root/Testing/Fuzz/lsan.supp" \
    "$build/bin/tfdFuzz$t" $(budget "$t") -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -max_len=8192 -print_final_stats=1 "${dict[@]}" \
    -artifact_prefix="$findings/" "$corpus" >"$build/fuzz-$t.log" 2>&1
}

echo "== fuzzing ${targets[*]}, $jobs at a time ($(budget DesignFile) ...)"
failed=()
running=0
for t in "${targets[@]}"; do
  rm -rf "$build/findings/$t"
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
for t in "${targets[@]}"; do
  log="$build/fuzz-$t.log"
  found=$(find "$build/findings/$t" -type f 2>/dev/null | sort)
  if [ -n "$found" ] || ! grep -q "^Done [0-9]* runs" "$log"; then
    failed+=("$t")
    echo "== $t: FINDING (log: $log)"
    grep -E "ERROR|BUG|runtime error|SUMMARY|Test unit written" "$log" | head -20 || tail -30 "$log"
    for f in $found; do
      echo "   reproduce: $build/bin/tfdFuzz$t $f"
      echo "   keep:      cp $f $root/Testing/Fuzz/regressions/$t/"
    done
  else
    echo "== $t: $(grep -E "^Done [0-9]* runs" "$log")"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "== fuzzing found problems in: ${failed[*]}" >&2
  exit 1
fi
echo "== fuzzing found nothing"
