#!/usr/bin/env bash
# Tests beyond ctest that need the built tree: each part runs when its piece exists.
set -euo pipefail
BUILD=${1:-build}
cd "$(dirname "$0")/.."
status=0
for part in scripts/test-parts/*.sh; do
  [ -e "$part" ] || continue
  echo "== $part"
  if ! bash "$part" "$BUILD"; then echo "FAILED: $part"; status=1; fi
done
exit $status
