#!/usr/bin/env bash
# Behaviour snapshot for refactors: the JSON of `plan` and `simulate` with --no-timings on the
# canonical scenes, written one file per case, so that two builds can be compared file by file.
#
#   scripts/behaviour-snapshot.sh CLI OUT_DIR            write OUT_DIR/*.json with the CLI given
#   scripts/behaviour-snapshot.sh --compare OLD_DIR NEW_DIR
#                                                        list every case that differs (exit 1 if any)
#
# Cases: every global planner on scene 1 (`plan`), every local planner on scenes 2 and 3
# (`simulate`, default global planner), and every scenario of scenarios/encounters/ with every
# local planner. The exit code of each run is kept too (OUT_DIR/*.rc), since "no feasible plan"
# (1) is behaviour. Runs go two at a time (xargs -P 2).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ "${1:-}" = "--compare" ]; then
  old=$2 new=$3 status=0 same=0
  for f in "$old"/*; do
    name=$(basename "$f")
    if [ ! -e "$new/$name" ]; then echo "missing in $new: $name"; status=1; continue; fi
    if cmp -s "$f" "$new/$name"; then same=$((same + 1)); else echo "differs: $name"; status=1; fi
  done
  for f in "$new"/*; do [ -e "$old/$(basename "$f")" ] || { echo "new in $new: $(basename "$f")"; status=1; }; done
  echo "behaviour-snapshot: $same identical file(s)"
  exit $status
fi

cli=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=$2
mkdir -p "$out"
scenes="$root/scenarios"
planners="astar astar-bspline astar-time rrt rrtstar coc-rrtstar reference ompl-rrtstar ompl-informed-rrtstar ompl-bitstar"
locals="none dwa dwa-colregs dwa-dstar proposed vo-colregs"

cases=()
for p in $planners; do cases+=("plan-scene1-$p|plan $scenes/scene1-currents.yaml --planner $p --seed 1"); done
for l in $locals; do
  cases+=("sim-scene2-$l|simulate $scenes/scene2-ships.yaml --local $l --seed 1")
  cases+=("sim-scene3-$l|simulate $scenes/scene3-dynamic.yaml --local $l --seed 1")
  for e in "$scenes"/encounters/*.yaml; do
    cases+=("sim-enc-$(basename "$e" .yaml)-$l|simulate $e --local $l --seed 1")
  done
done

run_case() {
  local name=${1%%|*} args=${1#*|}
  # shellcheck disable=SC2086
  "$cli" $args --no-timings --json "$out/$name.json" > /dev/null 2> "$out/$name.err" && rc=0 || rc=$?
  echo "$rc" > "$out/$name.rc"
  [ -s "$out/$name.err" ] || rm -f "$out/$name.err"
}
export -f run_case
export cli out
printf '%s\n' "${cases[@]}" | xargs -P 2 -I{} bash -c 'run_case "$@"' _ {}
echo "behaviour-snapshot: ${#cases[@]} cases in $out"
