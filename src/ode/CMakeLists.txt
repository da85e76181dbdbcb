# ---- ODE physics simulation (issue 3): depends on the core and the simulation library, never the
# reverse. ODE from Debian (libode-dev, double precision), found with pkg-config.
if(NOT PEDGAIT_BUILD_ODE)
  return()
endif()

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ODE QUIET IMPORTED_TARGET ode)
endif()
if(NOT ODE_FOUND)
  message(STATUS "pedgait: ODE not found (libode-dev); the physics simulation is not built")
  return()
endif()

file(GLOB pedgait_sim_ode_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pedgait_sim_ode ${pedgait_sim_ode_sources})
add_library(pedgait::sim_ode ALIAS pedgait_sim_ode)
target_include_directories(pedgait_sim_ode PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# ODE stays out of the public headers: a private dependency
target_link_libraries(pedgait_sim_ode PUBLIC pedgait::sim
  PRIVATE PkgConfig::ODE $<BUILD_INTERFACE:pedgait_warnings>)
set_target_properties(pedgait_sim_ode PROPERTIES EXPORT_NAME sim_ode POSITION_INDEPENDENT_CODE ON)
# lets sources that are built with or without this target tell (bench/ode_bench.cpp)
target_compile_definitions(pedgait_sim_ode INTERFACE PEDGAIT_HAVE_SIM_ODE=1)

# long checks of issue 3 (full paper-fig12 runs, rough-ground seeds): label `long`
if(PEDGAIT_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/ode/long/ode_long_test.cpp)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_executable(ode_long_test ${PROJECT_SOURCE_DIR}/tests/ode/long/ode_long_test.cpp)
  target_link_libraries(ode_long_test PRIVATE pedgait_sim_ode pedgait::sim GTest::gtest_main
    pedgait_warnings)
  target_compile_definitions(ode_long_test PRIVATE PEDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(ode_long_test DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS long TIMEOUT 1800 ENVIRONMENT "PEDGAIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
