#!/usr/bin/env bash
# Configures and builds pedgait in build/ (Release), and the browser viewer in viewer/dist/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPEDGAIT_BUILD_BENCH=ON > build.log 2>&1 ||
  { cat build.log; exit 1; }
cmake --build build -j"$jobs" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
# the viewer: one self-contained HTML file that every run inlines its data into
if [[ "${PEDGAIT_NO_VIEWER:-0}" != 1 ]]; then
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error && npm run build --silent) >> build.log 2>&1 ||
    { tail -30 build.log; echo "viewer build failed (runs still work, without view.html)"; }
fi
echo "built: build/app/pedgait"
