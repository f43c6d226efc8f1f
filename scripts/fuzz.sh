#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (+ ASan/UBSan) and fuzzes each for a bounded time.
# Fails on any crash, sanitizer report, leak or timeout. Crashing inputs found are kept under
# tests/data/fuzz-regressions/<target>/ and replayed first on every run.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
# Targets: every fuzz/fuzz_*.cpp (scenario, netcdf, geojson, shapefile, ais, gpx; docs/reliability.md).
# Seed corpora: fuzz/corpus/<target>/ (scripts/make-fuzz-corpus.py writes the reader ones; gpx/ is
# hand-written).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
BUILD=build-fuzz
CC=clang CXX=clang++ cmake -S . -B $BUILD -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUSVPLAN_FUZZ=ON \
  -DUSVPLAN_BUILD_TESTS=OFF -DUSVPLAN_BUILD_BENCH=OFF -DUSVPLAN_WITH_PYTHON=OFF -DUSVPLAN_WITH_OMPL=OFF >/dev/null
targets=$(cd fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//')
cmake --build $BUILD -j2 --target $targets
# Leaks inside libhdf5 (netCDF-4 files) are HDF5's, not ours: fuzz/lsan-suppressions.txt.
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan-suppressions.txt:print_suppressions=0"
# Targets whose exploratory fuzzing may still find open defects (space-separated, default none):
# a finding is printed and its input kept under tests/data/fuzz-findings/, but does not fail the
# run (regression replays always do). For a target with a known, not yet fixed finding only.
ADVISORY=${USVPLAN_FUZZ_ADVISORY:-}
status=0
for t in $targets; do
  name=${t#fuzz_}
  corpus=fuzz/corpus/$name
  regress=tests/data/fuzz-regressions/$name
  work=$BUILD/corpus-$name
  mkdir -p "$work" "$regress"
  if [ -n "$(ls -A "$regress" 2>/dev/null)" ]; then
    echo "== $t: replaying $(ls "$regress" | wc -l) regression inputs"
    "$BUILD/fuzz/$t" -runs=1 "$regress"/* >/dev/null 2>"$work.replay.log" || { echo "FAILED: $t regression"; tail -30 "$work.replay.log"; status=1; }
  fi
  echo "== $t: fuzzing ${SECONDS_EACH}s"
  if ! ASAN_OPTIONS=detect_leaks=1 "$BUILD/fuzz/$t" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -artifact_prefix="$regress/" -print_final_stats=1 "$work" "$corpus" >"$work.log" 2>&1; then
    if [[ " $ADVISORY " == *" $t "* ]]; then
      # Keep the input out of the replayed regressions (it is not fixed yet) but keep it.
      mkdir -p "tests/data/fuzz-findings/$name"
      for a in "$regress"/crash-* "$regress"/oom-* "$regress"/timeout-* "$regress"/leak-*; do
        [ -e "$a" ] && git ls-files --error-unmatch "$a" >/dev/null 2>&1 || { [ -e "$a" ] && mv "$a" "tests/data/fuzz-findings/$name/"; }
      done
      echo "FINDING (advisory, not fatal): $t (input moved to tests/data/fuzz-findings/$name/; log $work.log)"; tail -20 "$work.log"
    else
      echo "FAILED: $t (artifact kept in $regress/; log $work.log)"; tail -40 "$work.log"; status=1
    fi
  else
    grep -E "stat::number_of_executed_units|Done" "$work.log" | tail -2 || true
  fi
done
exit $status
