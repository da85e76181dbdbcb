#!/usr/bin/env bash
# The paper reproduction from a fresh Debian 12 machine: install, build, run
#   pedgait reproduce --out docs/reproduction --report docs/reproduction.md
set -euo pipefail
cd "$(dirname "$0")/.."
PEDGAIT_NO_BROWSER=1 scripts/setup-debian.sh
scripts/build.sh
build/app/pedgait reproduce --out docs/reproduction --report docs/reproduction.md "$@"
