#!/usr/bin/env bash
# shellcheck disable=SC2154  # out and bench_args are set by parse_shard_args (lib/shards.bash)
# The encounter benchmark as separate processes through GNU parallel, then one merge
# (docs/encounters.md, "Many processes, many machines"):
#
#   scripts/encounters-parallel.sh [-n SHARDS] [-j JOBS] [-c CLI] OUT_DIR [BENCH OPTIONS...]
#
# runs `usvplan bench --encounters BENCH_OPTIONS --shard i/SHARDS --out OUT_DIR/shards` for
# i = 0 .. SHARDS-1, JOBS at a time (default: one per CPU), then
# `usvplan bench --merge OUT_DIR/shards --out OUT_DIR`, which writes OUT_DIR/encounters.{jsonl,
# md,csv,png}: byte for byte what one process would write. Extra options for parallel itself
# (e.g. --sshloginfile FILE for many machines; see the docs) go in $ENCOUNTERS_PARALLEL_OPTS.
# Example: scripts/encounters-parallel.sh -n 8 out/enc --set random --count 1000 --local proposed
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=lib/shards.bash
source "$root/scripts/lib/shards.bash"
shards=4 cli="$root/build/usvplan"
opt_j=""
parse_shard_args "j:" "$@"
set -- "${bench_args[@]}"
jobs=$opt_j
check_shard_run encounters-parallel "$shards" "$cli"
command -v parallel > /dev/null || { echo "encounters-parallel: GNU parallel not found (scripts/install-deps.sh)" >&2; exit 2; }

fresh_shard_folder "$out"
# shellcheck disable=SC2086
seq 0 $((shards - 1)) | parallel --will-cite --halt now,fail=1 -j "${jobs:-100%}" --joblog "$out/shards/joblog" \
  ${ENCOUNTERS_PARALLEL_OPTS:-} -q \
  "$cli" bench --encounters "$@" --shard "{}/$shards" --out "$out/shards" > "$out/shards/parallel.log"
"$cli" bench --merge "$out/shards" --out "$out" > "$out/merge.log"
echo "encounters-parallel: $shards shards merged into $out/encounters.{jsonl,md,csv,png}"
