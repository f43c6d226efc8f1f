# Sourced by the test parts (scripts/test-parts/*.sh; this file is not one: extra-tests.sh runs
# *.sh only). `test_part_setup NAME BUILD_DIR TOOL...` sets root and cli (the built CLI) and
# exits 2 with a message naming the part when the CLI is not built or a tool is missing.
test_part_setup() {
  local name=$1 build=${2:-build}
  shift 2 || shift $#
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  [[ "$build" = /* ]] || build="$root/$build"
  cli="$build/usvplan"
  [ -x "$cli" ] || { echo "$name: $cli not built" >&2; exit 2; }
  local tool
  for tool in "$@"; do
    command -v "$tool" > /dev/null || { echo "$name: $tool not found (run scripts/install-deps.sh)" >&2; exit 2; }
  done
}
