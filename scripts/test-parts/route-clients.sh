#!/usr/bin/env bash
# Route exports read by clients that are not ours (docs/routes.md): the CLI exports a small
# geographic scenario's plan and run as .gpx .kml .geojson .plan .waypoints; gpsbabel and
# GDAL's ogrinfo read them back and scripts/route-clients-check.py compares their points with
# the CLI's own JSON (within 1e-6 degrees). Needs gpsbabel and gdal-bin (scripts/install-deps.sh).
#   scripts/test-parts/route-clients.sh [BUILD_DIR]     (default: build)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
test_part_setup route-clients "${1:-build}" gpsbabel ogrinfo python3

work="$(mktemp -d "${TMPDIR:-/tmp}/usvplan-route-clients-XXXXXX")"
trap 'rm -rf "$work"' EXIT
# An island between start and goal, so the route turns (start, vertices, goal), near 55.2N 10.85E.
cat > "$work/scene.yaml" <<'EOF'
format: 1
name: route-clients
description: a harbour approach around one island
origin: {lat: 55.2, lon: 10.85}
bounds: [[-300, -300], [300, 300]]
start: {position: [-200, 0], heading: 0}
goal: {position: [200, 50], tolerance: 10}
vessel: {speed: 5}
obstacles:
  static:
    - polygon: [[-40, -60], [40, -60], [40, 30], [-40, 30]]
EOF

cd "$work"
for ext in gpx kml geojson plan waypoints; do
  "$cli" simulate scene.yaml --global astar --local none --seed 1 --no-timings --json "run-$ext.json" \
    --export "run.$ext" --export-start 2024-06-01T08:00:00Z > "simulate-$ext.log" 2>&1 \
    || { cat "simulate-$ext.log" >&2; exit 1; }
  # One seed, no timings: byte-identical runs, so every export is checked against one JSON.
  cmp -s "run-$ext.json" run-gpx.json || { echo "route-clients: the $ext run differs from the gpx run" >&2; exit 1; }
done
cp run-gpx.json run.json
"$cli" plan scene.yaml --planner astar --json plan.json --export plan.gpx > plan.log 2>&1 || { cat plan.log >&2; exit 1; }
python3 "$root/scripts/route-clients-check.py" "$work"
