#!/usr/bin/env bash
# The encounter benchmark's shards as separate processes through GNU parallel equal one process:
# 24 random encounters with the proposed planner in 4 shards (scripts/encounters-parallel.sh),
# merged, then compared file by file (JSON Lines, Markdown, CSV, PNG) with a single run.
# Needs GNU parallel (scripts/install-deps.sh).
#   scripts/test-parts/encounters-parallel.sh [BUILD_DIR]     (default: build)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
test_part_setup encounters-parallel "${1:-build}" parallel

work="$(mktemp -d "${TMPDIR:-/tmp}/usvplan-encounters-parallel-XXXXXX")"
trap 'rm -rf "$work"' EXIT
options=(--set random --count 24 --seed 11 --local proposed --scenes "$root/scenarios")
"$cli" bench --encounters "${options[@]}" --out "$work/single" > "$work/single.log" 2>&1 \
  || { cat "$work/single.log" >&2; exit 1; }
bash "$root/scripts/encounters-parallel.sh" -n 4 -j 2 -c "$cli" "$work/sharded" "${options[@]}"
[ "$(ls "$work"/sharded/shards/encounters.shard-*-of-4.jsonl | wc -l)" -eq 4 ] \
  || { echo "encounters-parallel: expected 4 shard files" >&2; exit 1; }
for f in encounters.jsonl encounters.md encounters.csv encounters.png; do
  cmp "$work/single/$f" "$work/sharded/$f" || { echo "encounters-parallel: $f of the shards differs from one process" >&2; exit 1; }
done
[ "$(wc -l < "$work/single/encounters.jsonl")" -eq 24 ] || { echo "encounters-parallel: expected 24 records" >&2; exit 1; }
echo "encounters-parallel: 4 shards through GNU parallel = one process (24 encounters, 4 files identical)"
