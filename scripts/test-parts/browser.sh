#!/usr/bin/env bash
# The replay page in headless Chromium (playwright-core from npm): no console errors, the slider moves own ship.
set -euo pipefail
exec bash "$(dirname "$0")/../browser-test.sh" "${1:-build}"
