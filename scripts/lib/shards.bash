# Shared by scripts/encounters-parallel.sh and scripts/encounters-slurm.sh (sourced): their
# command line, the checks of a sharded run's arguments and its clean shard folder.

# usage: the calling script's header comment, to stderr, and exit 2.
usage() {
  sed -n '2,/^[^#]/p' "$0" | grep '^#' | grep -v '^# shellcheck' | sed 's/^# \{0,1\}//' >&2
  exit 2
}

# parse_shard_args EXTRA_FLAGS "$@": reads [-n SHARDS] [-c CLI] [EXTRA FLAGS] OUT_DIR
# [BENCH OPTIONS...]. Sets shards and cli (their defaults set by the caller beforehand), out and
# the array bench_args; each extra flag's value goes in opt_<letter> (e.g. EXTRA_FLAGS "p:t:"
# sets opt_p and opt_t). A wrong flag or no OUT_DIR prints the usage.
parse_shard_args() {
  local extra=$1 flag OPTIND=1
  shift
  while getopts "n:c:${extra}h" flag; do
    case $flag in
      n) shards=$OPTARG ;;
      c) cli=$OPTARG ;;
      h | \?) usage ;;
      *) printf -v "opt_$flag" '%s' "$OPTARG" ;;
    esac
  done
  shift $((OPTIND - 1))
  [ $# -ge 1 ] || usage
  # shellcheck disable=SC2034  # out and bench_args are the caller's
  out=$1
  shift
  # shellcheck disable=SC2034
  bench_args=("$@")
}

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
