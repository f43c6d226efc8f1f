#!/usr/bin/env bash
# Before/after figures for a refactor in one run (issue 16, "no slowdown beyond noise"): the
# hot-path micro-benchmarks, Table 5's planner CPU and scene 3's real-time factor, each run with
# the old and the new build in turn (A B A B ...), so that the machine's load falls on both alike.
#
#   scripts/before-after-bench.sh OLD_DIR NEW_DIR [ROUNDS]
#
# OLD_DIR and NEW_DIR each hold `usvplan` and `bench/bench_hotpaths`, `bench/bench_simulation`
# (a build tree, or a copy of one). Prints every figure and the new/old ratio of the medians.
set -euo pipefail
old=$1 new=$2 rounds=${3:-3}
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for r in $(seq "$rounds"); do
  for side in old new; do
    dir=${!side}
    "$dir/bench/bench_hotpaths" --benchmark_format=json > "$tmp/hot.$side.$r.json" 2>/dev/null
    "$dir/bench/bench_simulation" --seeds 3 --scenes "$root/scenarios" 2>&1 | grep -i 'median' >> "$tmp/sim.$side.txt" || true
    "$dir/usvplan" bench --table 5 --runs 3 --scenes "$root/scenarios" --out "$tmp/t5.$side.$r" > /dev/null 2>&1
  done
done

python3 - "$tmp" <<'PY'
import csv, glob, json, os, re, statistics, sys
tmp = sys.argv[1]
def hot(side):
    rows = {}
    for f in glob.glob(f"{tmp}/hot.{side}.*.json"):
        for b in json.load(open(f))["benchmarks"]:
            rows.setdefault(b["name"], []).append(float(b["cpu_time"]))
    return rows
o, n = hot("old"), hot("new")
print(f"{'bench_hotpaths (CPU time in its unit, median of rounds)':60} {'old':>12} {'new':>12} {'new/old':>8}")
for name in o:
    if name in n:
        a, b = statistics.median(o[name]), statistics.median(n[name])
        print(f"{name[:60]:60} {a:12.1f} {b:12.1f} {b / a:8.3f}")
def t5(side):
    cpu = {}
    for f in glob.glob(f"{tmp}/t5.{side}.*/table5.jsonl"):
        for line in open(f):
            j = json.loads(line)
            m = dict(j["metrics"])
            if "compute_time" in m: cpu.setdefault(j["planner"], []).append(m["compute_time"])
    return cpu
o, n = t5("old"), t5("new")
print(f"\n{'Table 5: planner CPU s (median over runs and rounds)':60} {'old':>12} {'new':>12} {'new/old':>8}")
for k in sorted(o):
    if k in n:
        a, b = statistics.median(o[k]), statistics.median(n[k])
        print(f"{k:60} {a:12.4f} {b:12.4f} {b / a:8.3f}")
for side in ("old", "new"):
    print(f"\nscene 3 real-time factor, {side}:")
    print(open(f"{tmp}/sim.{side}.txt").read().rstrip())
PY
