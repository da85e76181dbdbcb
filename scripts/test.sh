#!/usr/bin/env bash
# Every test from a fresh Debian 12 machine: install, build, then
#  1. the unit, property and behaviour tests (ctest; the physics long checks included),
#  2. the example, run,
#  3. the same tests built with AddressSanitizer and UndefinedBehaviorSanitizer,
#  4. an outside project built against the installed library (find_package(pedgait)), and the
#     Python module imported from the installed prefix in a clean environment,
#  5. the planner in every mode and the readers of robot files, scenarios, command tables and run
#     logs fuzzed, each for a bounded time (scripts/fuzz.sh),
#  6. the viewer's end-to-end tests in headless Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh
jobs=$(nproc)

echo "== 1. tests"
ctest --test-dir build -j"$jobs" --output-on-failure

echo "== 2. sanitizers (ASan + UBSan)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPEDGAIT_SANITIZE=ON \
  -DPEDGAIT_BUILD_BENCH=OFF > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
cmake --build build-asan -j"$jobs" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
# the random invariants under the sanitizers: 3*10^5 cycles per case (every mode, as stage 1,
# which runs 10^6; the sanitizers look for memory and undefined behaviour, not for rare states)
PEDGAIT_RANDOM_CYCLES=${PEDGAIT_RANDOM_CYCLES:-300000} \
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -j"$jobs" --output-on-failure -LE long

echo "== 3. install and use from another project"
rm -rf build-install build-consumer
cmake --install build --prefix "$PWD/build-install" > /dev/null
cmake -S tests/install -B build-consumer -DCMAKE_PREFIX_PATH="$PWD/build-install" > /dev/null
cmake --build build-consumer > /dev/null
build-consumer/consumer > /dev/null && echo "consumer built with find_package(pedgait) and ran"
# the Python module from the installed prefix, in a clean environment, away from the tree
if [[ -d build-install/lib/python3/dist-packages/pedgait ]]; then
  (cd /tmp && env -i PATH=/usr/bin:/bin \
    PYTHONPATH="$OLDPWD/build-install/lib/python3/dist-packages" /usr/bin/python3 -c '
import pedgait, pathlib
assert pathlib.Path(pedgait.__file__).parts[-4:-1] == ("python3", "dist-packages", "pedgait"), pedgait.__file__
r = pedgait.chariot3()
p = pedgait.Planner(r, pedgait.gait("free", r))
out = p.update(0.2, 0.1)
assert out.result == pedgait.Result.OK and len(out.legs) == 4
print("pedgait", pedgait.__version__, "imported from", pedgait.__file__)')
else
  echo "no Python module in the installed prefix (pybind11 missing?)" >&2
  exit 1
fi

echo "== 4. fuzzing the planner and the readers of outside input (libFuzzer, 30 s each)"
scripts/fuzz.sh 30

echo "== 5. viewer end-to-end (headless Chromium)"
if [[ "${PEDGAIT_NO_BROWSER:-0}" == 1 ]]; then
  echo "skipped (PEDGAIT_NO_BROWSER=1)"
else
  PEDGAIT_BIN=build/app/pedgait viewer/run-e2e.sh
fi
echo "all tests passed"
