# Shared by scripts/encounters-parallel.sh and scripts/encounters-slurm.sh (sourced): the checks
# of a sharded run's arguments and its clean shard folder.

# check_shard_run NAME SHARDS CLI: exits 2 with a message for a shard count that is not a
# positive whole number or a CLI that is not an executable.
check_shard_run() {
  local name=$1 shards=$2 cli=$3
  [[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$name: -n needs a positive whole number, got '$shards'" >&2; exit 2; }
  [ -x "$cli" ] || { echo "$name: $cli is not an executable (pass -c CLI)" >&2; exit 2; }
}

# fresh_shard_folder OUT: OUT/shards exists and holds no shard of an earlier run (it would be
# merged too).
fresh_shard_folder() {
  mkdir -p "$1/shards"
  rm -f "$1"/shards/encounters.shard-*-of-*.*
}
