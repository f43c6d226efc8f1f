#!/usr/bin/env bash
# The README's two set-up commands, on a bare Debian 12 (base system only, as root or as a user
# with sudo) or on a machine that has everything already:
#
#   ./setup.sh run       install the build packages, build the library and the CLI, run the
#                        main job (scene 3; results and pictures under out/) = `make run`
#   ./setup.sh test      install the test packages too, build everything, pass the test suite
#                        = `make test`
#   ./setup.sh package   install the packaging tools too, write usvplan_<version>_amd64.deb
#                        = `make package`
#
# It needs only bash: scripts/install-deps.sh brings make, the compiler, CMake and the libraries
# (apt-get, through sudo when not root), then make does the rest. Extra arguments go to make
# (e.g. `./setup.sh test JOBS=4`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
target=${1:-}
case "$target" in
  run) groups=(build) ;;
  test) groups=(build test) ;;
  package) groups=(build package) ;;
  *) echo "usage: ./setup.sh run|test|package [MAKE ARGUMENTS...]" >&2; exit 2 ;;
esac
shift
bash scripts/install-deps.sh "${groups[@]}"
exec make "$target" "$@"
