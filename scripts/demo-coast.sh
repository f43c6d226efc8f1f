#!/usr/bin/env bash
# The real-data demo in one command: a USV sails north up the Great Belt (Denmark) along the real
# coastline (GSHHG at full resolution, 150 m margin), through a gridded NetCDF current, among AIS
# ships; COC-RRT* plans, the proposed COLREGs + D* local planner sails. See docs/real-data.md.
# Without GSHHG full (gmt-gshhg-full) or a build without GMT it sails demo-crude.yaml instead.
#
#   scripts/demo-coast.sh [BUILD_DIR]      (default: build)
#
# Writes out/demo/demo.json (results), out/demo/demo.png (the picture), out/demo/demo.html
# (a replay). Regenerates scenarios/demo-coast/ data first when a file is missing (python3).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
CLI="$BUILD/usvplan"
SCENE=scenarios/demo-coast/demo.yaml
OUT=out/demo

if [ ! -x "$CLI" ]; then
  echo "demo-coast: $CLI not found: build first (make build, or cmake --build $BUILD)" >&2
  exit 2
fi
for f in currents.nc ais.csv gshhs-great-belt.geojson; do
  if [ ! -f "scenarios/demo-coast/$f" ]; then
    echo "demo-coast: scenarios/demo-coast/$f missing: regenerating with scripts/make-demo-data.py"
    python3 scripts/make-demo-data.py
    break
  fi
done
if ! why=$("$CLI" check "$SCENE" 2>&1 >/dev/null); then
  echo "demo-coast: $SCENE cannot be loaded here: $why" >&2
  SCENE=scenarios/demo-coast/demo-crude.yaml
  echo "demo-coast: sailing $SCENE (the crude coastline) instead" >&2
  if [ ! -f /usr/share/cartopy/data/shapefiles/gshhs/c/GSHHS_c_L1.shp ]; then
    echo "demo-coast: GSHHS shapefile not installed (apt-get install python-cartopy-data): using the extracted copy"
  fi
fi

mkdir -p "$OUT"
"$CLI" check "$SCENE"
set +e
"$CLI" simulate "$SCENE" --global coc-rrtstar --local proposed --seed 1 \
  --json "$OUT/demo.json" --png "$OUT/demo.png" --html "$OUT/demo.html"
rc=$?
set -e
echo "demo-coast: results $OUT/demo.json  picture $OUT/demo.png  replay $OUT/demo.html (exit $rc)"
exit $rc
