#!/usr/bin/env bash
# The archipelago voyage in one command (docs/real-data.md, "The archipelago voyage"): Turku to
# Utö through the Turku archipelago on GSHHG at full resolution (about 3000 islands, 34 000
# vertices), with a gridded current and 20 AIS ships. Needs a build with GMT and Debian's
# gmt-gshhg-full (scripts/install-deps.sh installs both).
#
#   scripts/archipelago.sh [BUILD_DIR]      (default: build)
#
# Writes out/archipelago/plan.png (astar-time and coc-rrtstar through the channels),
# out/archipelago/voyage.{json,png,html} (the voyage with the proposed local planner; the
# replay page is about 4 MB; docs/replay/archipelago-turku-uto.html is a copy). Regenerates the scenario's data first when a file is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
CLI="$BUILD/usvplan"
SCENE=scenarios/archipelago/turku-uto.yaml
OUT=out/archipelago

if [ ! -x "$CLI" ]; then
  echo "archipelago: $CLI not found: build first (make build, or cmake --build $BUILD)" >&2
  exit 2
fi
for f in currents.nc ais.csv; do
  if [ ! -f "scenarios/archipelago/$f" ]; then
    echo "archipelago: scenarios/archipelago/$f missing: regenerating with scripts/make-archipelago-data.py"
    python3 scripts/make-archipelago-data.py
    break
  fi
done
mkdir -p "$OUT"
"$CLI" check "$SCENE"
"$CLI" plan "$SCENE" --planner astar-time,coc-rrtstar --iterations 100000 --png "$OUT/plan.png"
set +e
"$CLI" simulate "$SCENE" --global astar-time --local proposed --seed 1 \
  --json "$OUT/voyage.json" --png "$OUT/voyage.png" --html "$OUT/voyage.html"
rc=$?
set -e
echo "archipelago: plan $OUT/plan.png  voyage $OUT/voyage.json $OUT/voyage.png  replay $OUT/voyage.html (exit $rc)"
exit $rc
