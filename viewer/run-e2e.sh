#!/usr/bin/env bash
# The viewer's whole check: npm ci, build (typecheck + single-file bundle), then the end-to-end
# tests in Debian's headless Chromium. Exits non-zero on any failure.
#
#   PEDGAIT_BIN=/path/to/pedgait viewer/run-e2e.sh
#
# With PEDGAIT_BIN the replay is a real `pedgait run` of paper-fig12 and the `serve` and `view`
# tests run; without it the replay uses the fixture (tests/make-fixture.mjs) and those are skipped.
# Screenshots go to viewer/test-artifacts/.
set -euo pipefail

chromium_bin="${CHROMIUM:-/usr/bin/chromium}"
if [[ ! -x "$chromium_bin" ]]; then
  echo "run-e2e.sh: $chromium_bin not found (apt-get install -y chromium)" >&2
  exit 1
fi
if [[ -n "${PEDGAIT_BIN:-}" ]]; then
  if [[ ! -x "$PEDGAIT_BIN" ]]; then
    echo "run-e2e.sh: PEDGAIT_BIN=$PEDGAIT_BIN is not an executable" >&2
    exit 1
  fi
  PEDGAIT_BIN="$(realpath "$PEDGAIT_BIN")"
  export PEDGAIT_BIN
else
  echo "run-e2e.sh: PEDGAIT_BIN not set: replay tests use the fixture, serve/view tests are skipped"
fi
cd "$(dirname "$0")"

npm ci --no-audit --no-fund
npm run build
# the tool inlines the viewer just built, whatever tree it was compiled in
export PEDGAIT_VIEWER_HTML="$PWD/dist/index.html"
rm -rf test-artifacts
mkdir -p test-artifacts
node --test --test-concurrency=1 tests/
