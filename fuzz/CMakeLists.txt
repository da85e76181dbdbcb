# libFuzzer targets, built only with -DPEDGAIT_FUZZ=ON and clang (scripts/fuzz.sh):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DPEDGAIT_FUZZ=ON
# Each target's corpus is fuzz/corpus/<name>; the inputs that once broke something are kept there
# too, and the regression tests replay them in the ordinary build.
function(pedgait_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

pedgait_add_fuzzer(planner_fuzz pedgait::sim)
