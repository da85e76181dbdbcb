#!/usr/bin/env bash
# Fuzzes the planner in every mode, on every robot of fuzz/robots.hpp and with gait changes
# (fuzz/planner_case.hpp), and the readers of outside input (fuzz/: robot file, YAML scenario,
# CSV command table, run log, gait file) with libFuzzer and clang-14, each for SECONDS (default
# 20), from the corpora in fuzz/corpus/. New inputs go to build-fuzz/corpus/ (not into the
# repository); a crash, a hang (5 s) or a leak stops with the input in build-fuzz/ and a non-zero
# exit. Keep such an input in fuzz/regressions/<target>/ once fixed: tests/sim/fuzz_inputs_test.cpp
# reads it every run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPEDGAIT_FUZZ=ON -DPEDGAIT_BUILD_TESTS=OFF -DPEDGAIT_BUILD_APP=OFF -DPEDGAIT_BUILD_ODE=OFF \
  -DPEDGAIT_BUILD_BENCH=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
targets=(robot_yaml robot_run scenario_yaml command_table run_log planner gait_yaml)
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >> build-fuzz.log 2>&1 ||
  { tail -50 build-fuzz.log; exit 1; }
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  build-fuzz/fuzz/fuzz_"$t" -max_total_time="$seconds" -max_len=4096 -timeout=5 \
    -rss_limit_mb=2048 -artifact_prefix="build-fuzz/$t-" -print_final_stats=1 \
    "build-fuzz/corpus/$t" "fuzz/corpus/$t" > "build-fuzz/$t.log" 2>&1 ||
    { tail -40 "build-fuzz/$t.log"; echo "fuzz_$t failed: input in build-fuzz/$t-*"; exit 1; }
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/$t.log" | grep -o '[0-9]*$')
  echo "fuzz_$t: ${runs:-?} inputs in ${seconds} s, no crash"
done
