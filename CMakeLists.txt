cmake_minimum_required(VERSION 3.25)
project(pedgait VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PEDGAIT_BUILD_TESTS "Build the tests" ON)
option(PEDGAIT_BUILD_BENCH "Build the benchmarks" ON)
option(PEDGAIT_BUILD_APP "Build the pedgait command-line tool" ON)
option(PEDGAIT_BUILD_ODE "Build the ODE physics simulation" ON)
option(PEDGAIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PEDGAIT_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; instruments everything)" OFF)
# the Python module (docs/python.md): on when pybind11 is found; off in instrumented builds, which
# Debian's Python cannot load
option(PEDGAIT_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(pedgait_warnings INTERFACE)
target_compile_options(pedgait_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(PEDGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PEDGAIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PEDGAIT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)

# ---- core library: robot model, geometry, kinematics, gaits, planner (depends on yaml-cpp only)
file(GLOB pedgait_core_sources CONFIGURE_DEPENDS src/core/*.cpp)
add_library(pedgait ${pedgait_core_sources})
add_library(pedgait::pedgait ALIAS pedgait)
target_include_directories(pedgait PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# yaml-cpp is public: include/pedgait/yaml_reader.hpp takes and returns YAML::Node
target_link_libraries(pedgait PUBLIC yaml-cpp PRIVATE $<BUILD_INTERFACE:pedgait_warnings>)
set_target_properties(pedgait PROPERTIES EXPORT_NAME pedgait POSITION_INDEPENDENT_CODE ON)

# ---- simulation library: scenarios, kinematic simulator, run log, metrics (depends on the core)
find_package(nlohmann_json REQUIRED)
file(GLOB pedgait_sim_sources CONFIGURE_DEPENDS src/sim/*.cpp)
add_library(pedgait_sim ${pedgait_sim_sources})
add_library(pedgait::sim ALIAS pedgait_sim)
target_include_directories(pedgait_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pedgait_sim PUBLIC pedgait PRIVATE yaml-cpp nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:pedgait_warnings>)
set_target_properties(pedgait_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)

# ---- optional parts, each depending on the core, never the reverse
foreach(part baselines ode)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${part}/CMakeLists.txt)
    add_subdirectory(src/${part})
  endif()
endforeach()

if(PEDGAIT_BUILD_APP)
  add_subdirectory(app)
endif()

if(PEDGAIT_FUZZ)
  add_subdirectory(fuzz)
endif()


if(PEDGAIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

set(PEDGAIT_HAVE_PYTHON OFF)
if(PEDGAIT_BUILD_PYTHON AND PEDGAIT_BUILD_APP AND NOT PEDGAIT_SANITIZE AND NOT PEDGAIT_FUZZ)
  # Debian's Python, whatever python3 comes first on PATH
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the module")
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(PEDGAIT_HAVE_PYTHON ON)
    add_subdirectory(python)
  else()
    message(WARNING "pybind11 not found (apt-get install pybind11-dev python3-dev python3-numpy): "
      "the Python module will not be built")
  endif()
endif()

if(PEDGAIT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# ---- install: find_package(pedgait) gives pedgait::pedgait and pedgait::sim
set(pedgait_installed pedgait pedgait_sim)
set(PEDGAIT_EXPORT_ODE OFF)
foreach(part pedgait_baselines pedgait_sim_ode)
  if(TARGET ${part})
    list(APPEND pedgait_installed ${part})
  endif()
endforeach()
if(TARGET pedgait_sim_ode)
  set(PEDGAIT_EXPORT_ODE ON)
endif()
install(TARGETS ${pedgait_installed} EXPORT pedgaitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/pedgait DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES robots/chariot3.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/pedgait/robots)
install(EXPORT pedgaitTargets NAMESPACE pedgait:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pedgait)
configure_package_config_file(cmake/pedgaitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pedgaitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pedgait)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pedgaitConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pedgaitConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/pedgaitConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pedgait)
