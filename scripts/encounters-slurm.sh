#!/usr/bin/env bash
# shellcheck disable=SC2154  # out and bench_args are set by parse_shard_args (lib/shards.bash)
# The encounter benchmark on a Slurm cluster (docs/encounters.md, "Many processes, many
# machines"): one shard per array task, then a merge job that waits for the whole array.
#
#   scripts/encounters-slurm.sh [-n SHARDS] [-c CLI] [-p PARTITION] [-t TIME] OUT_DIR [BENCH OPTIONS...]
#
# submits `usvplan bench --encounters BENCH_OPTIONS --shard $SLURM_ARRAY_TASK_ID/SHARDS --out
# OUT_DIR/shards` as an array 0..SHARDS-1 and `usvplan bench --merge OUT_DIR/shards --out
# OUT_DIR` with --dependency=afterok on it. OUT_DIR and CLI must be on a file system every node
# sees (the same build everywhere). Prints the two job ids. SBATCH_EXTRA adds sbatch options.
# Example: scripts/encounters-slurm.sh -n 50 /shared/enc --set random --count 1000 --model both
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=lib/shards.bash
source "$root/scripts/lib/shards.bash"
shards=16 cli="$root/build/usvplan"
opt_p="" opt_t="01:00:00"
parse_shard_args "p:t:" "$@"
set -- "${bench_args[@]}"
partition=$opt_p limit=$opt_t
check_shard_run encounters-slurm "$shards" "$cli"
command -v sbatch > /dev/null || { echo "encounters-slurm: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }
cli="$(cd "$(dirname "$cli")" && pwd)/$(basename "$cli")"
mkdir -p "$out/slurm"
out="$(cd "$out" && pwd)"
fresh_shard_folder "$out"

bench_line=$(printf '%q ' "$@")
common=(--parsable --time="$limit" --output="$out/slurm/%x-%A_%a.log")
[ -n "$partition" ] && common+=(--partition="$partition")
# shellcheck disable=SC2206
[ -n "${SBATCH_EXTRA:-}" ] && common+=(${SBATCH_EXTRA})

array_id=$(sbatch "${common[@]}" --job-name=usvplan-encounters --array="0-$((shards - 1))" --ntasks=1 --cpus-per-task=1 \
  --wrap="exec '$cli' bench --encounters $bench_line --shard \"\$SLURM_ARRAY_TASK_ID/$shards\" --out '$out/shards'")
merge_id=$(sbatch "${common[@]}" --job-name=usvplan-encounters-merge --dependency="afterok:$array_id" --ntasks=1 \
  --wrap="exec '$cli' bench --merge '$out/shards' --out '$out'")
echo "encounters-slurm: array job $array_id ($shards shards), merge job $merge_id -> $out/encounters.{jsonl,md,csv,png}"
