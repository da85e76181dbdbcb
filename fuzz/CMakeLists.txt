# libFuzzer targets of the readers of outside input (issue 11), built with -DPEDGAIT_FUZZ=ON and
# clang (scripts/fuzz.sh). Each links the instrumented core and simulation libraries; the robots
# they drive are read from the source tree (robots.hpp).
foreach(target fuzz_robot_yaml fuzz_robot_run fuzz_scenario_yaml fuzz_command_table fuzz_run_log
    fuzz_planner fuzz_gait_yaml)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE pedgait::sim pedgait_warnings)
  target_compile_definitions(${target} PRIVATE PEDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
