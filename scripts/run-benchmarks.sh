#!/usr/bin/env bash
# Builds and runs every benchmark (docs/benchmarks.md); writes out/bench/*.txt (and the tables'
# .csv / .jsonl). `make bench` calls this with its build folder.
#
#   scripts/run-benchmarks.sh [BUILD]        BUILD defaults to build
#   RUNS=20            seeds per (pair, planner) of usvplan bench
#   TABLES="4 5 6 7 8" which tables to reproduce
#   TTQ_SEEDS=5        seeds of bench_time_to_quality; TTQ_MAX=256000 its largest budget
#   JOBS=2             build parallelism (the project's machines have 2 cores)
set -euo pipefail
BUILD=${1:-build}
RUNS=${RUNS:-20}
TABLES=${TABLES:-"4 5 6 7 8"}
TTQ_SEEDS=${TTQ_SEEDS:-5}
TTQ_MAX=${TTQ_MAX:-256000}
JOBS=${JOBS:-2}
cd "$(dirname "$0")/.."
OUT=out/bench
mkdir -p "$OUT"

# Every bench/bench_*.cpp is one program (bench/CMakeLists.txt).
BENCHES=$(for f in bench/bench_*.cpp; do basename "$f" .cpp; done)
# shellcheck disable=SC2086
cmake --build "$BUILD" -j"$JOBS" --target usvplan_cli $BENCHES

{
  echo "date:     $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "commit:   $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (modified)')"
  echo "cpu:      $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
  echo "nproc:    $(nproc)"
  echo "load:     $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min)"
  echo "build:    $(grep -m1 CMAKE_BUILD_TYPE "$BUILD/CMakeCache.txt" | cut -d= -f2)"
  echo "compiler: $(g++ --version | head -1)"
} | tee "$OUT/machine.txt"

echo "== micro-benchmarks"
"$BUILD/bench/bench_hotpaths" --benchmark_min_time=0.2 | tee "$OUT/hotpaths.txt"

echo "== time to quality (scene 1)"
"$BUILD/bench/bench_time_to_quality" --seeds "$TTQ_SEEDS" --max-iterations "$TTQ_MAX" | tee "$OUT/time_to_quality.txt"

echo "== memory"
"$BUILD/bench/bench_memory" | tee "$OUT/memory.txt"

# The other engineers' micro-benchmarks (e.g. bench_dwa), with their defaults.
for b in $BENCHES; do
  case "$b" in bench_hotpaths|bench_time_to_quality|bench_memory) continue ;; esac
  echo "== $b"
  "$BUILD/bench/$b" | tee "$OUT/${b#bench_}.txt"
done

for t in $TABLES; do
  echo "== table $t"
  # The command writes $OUT/table$t.{txt,csv,jsonl}; its stdout adds the wall time.
  "$BUILD/usvplan" bench --table "$t" --runs "$RUNS" --out "$OUT" | tee "$OUT/table$t-run.txt"
done
echo "results in $OUT/"
