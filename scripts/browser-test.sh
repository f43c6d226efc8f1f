#!/usr/bin/env bash
# Browser test of the HTML replay page (docs/pictures.md): makes a replay, opens it in
# headless Chromium through playwright-core and checks it plays without errors.
#
#   scripts/browser-test.sh [BUILD_DIR]     (default: build)
#
# The replay comes from the CLI (`usvplan simulate scenarios/scene2-ships.yaml --global astar
# --local none --html ...`); when that is not available (or fails) it comes from the unit test
# that writes one (PlotReplay.SelfContainedPageWithTheRunEmbedded). Needs Debian's chromium,
# nodejs and npm (scripts/install-deps.sh test); installs the pinned npm package into tests/node_modules
# when it is missing. Exit code: 0 pass, non-zero on any failure.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
[[ "$build" = /* ]] || build="$root/$build"
out="$root/out"
mkdir -p "$out"

for tool in node npm; do
  command -v "$tool" > /dev/null || { echo "browser-test: $tool not found (run scripts/install-deps.sh test)" >&2; exit 2; }
done
chromium="${CHROMIUM:-/usr/bin/chromium}"
[ -x "$chromium" ] || { echo "browser-test: $chromium not found (run scripts/install-deps.sh test)" >&2; exit 2; }

# The pinned playwright-core (tests/package-lock.json; 1.61.x, the last that runs on Debian 12's
# nodejs 18) is installed when it is missing or another version is there.
want=$(sed -n '/"node_modules\/playwright-core"/,/}/s/.*"version": *"\([^"]*\)".*/\1/p' "$root/tests/package-lock.json")
have=$(sed -n 's/.*"version": *"\([^"]*\)".*/\1/p' "$root/tests/node_modules/playwright-core/package.json" 2>/dev/null | head -1 || true)
if [ "$have" != "$want" ]; then
  echo "browser-test: installing playwright-core $want (tests/package-lock.json)"
  (cd "$root/tests" && npm ci --no-audit --no-fund --loglevel=error)
fi

replay="$out/replay.html"
rm -f "$replay"
cli="$build/usvplan"
if [ -x "$cli" ]; then
  echo "browser-test: replay of scene 2 from the CLI"
  if ! "$cli" simulate "$root/scenarios/scene2-ships.yaml" --global astar --local none --html "$replay" > "$out/replay-simulate.log" 2>&1; then
    # Exit code 1 (goal not reached) still writes a page worth replaying; anything else does not.
    [ -s "$replay" ] || { echo "browser-test: simulate wrote no replay (see $out/replay-simulate.log)"; rm -f "$replay"; }
  fi
fi
if [ ! -s "$replay" ]; then
  tests="$build/tests/usvplan_tests"
  [ -x "$tests" ] || { echo "browser-test: neither $cli nor $tests can make a replay; build first" >&2; exit 2; }
  replay="$out/test-replay.html"
  echo "browser-test: replay from the unit test"
  USVPLAN_KEEP_REPLAY="$replay" "$tests" --gtest_filter='PlotReplay.SelfContainedPageWithTheRunEmbedded' > "$out/replay-gtest.log" 2>&1 \
    || { cat "$out/replay-gtest.log" >&2; exit 1; }
fi

CHROMIUM="$chromium" node "$root/tests/replay_browser_test.mjs" "$replay" "$out/replay-screenshot.png"
