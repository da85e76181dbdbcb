#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, AddressSanitizer and UndefinedBehaviorSanitizer) in
# build-fuzz/ and runs each for a bounded time (PEDGAIT_FUZZ_SECONDS, default 60) on a copy of its
# corpus in fuzz/corpus/<name>. A crash stops the script; the input is left in build-fuzz/ and,
# once fixed, belongs in the corpus (the regression tests replay it).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${PEDGAIT_FUZZ_SECONDS:-60}
jobs=$(nproc)
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPEDGAIT_FUZZ=ON -DPEDGAIT_BUILD_TESTS=OFF -DPEDGAIT_BUILD_APP=OFF -DPEDGAIT_BUILD_BENCH=OFF \
  -DPEDGAIT_BUILD_ODE=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j"$jobs" >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
for corpus in fuzz/corpus/*/; do
  name=$(basename "$corpus")
  target="build-fuzz/fuzz/${name}_fuzz"
  [[ -x "$target" ]] || { echo "no fuzz target for corpus $name"; exit 1; }
  work=$(mktemp -d)
  cp "$corpus"* "$work"/
  (cd build-fuzz && "../$target" -max_total_time="$seconds" -print_final_stats=1 "$work" \
    > "fuzz-$name.log" 2>&1) || { tail -40 "build-fuzz/fuzz-$name.log"; exit 1; }
  echo "fuzz $name: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/fuzz-$name.log" \
    | grep -o '[0-9]*$') inputs in ${seconds} s, no failure"
  rm -rf "$work"
done
