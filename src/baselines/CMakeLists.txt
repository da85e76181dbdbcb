# Baseline gaits (simple trot, intermittent trot, fixed-period trot) and the side-by-side
# benchmark of all gaits; depends on the simulation library, never the reverse.
file(GLOB pedgait_baselines_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pedgait_baselines ${pedgait_baselines_sources})
add_library(pedgait::baselines ALIAS pedgait_baselines)
target_include_directories(pedgait_baselines PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(pedgait_baselines PUBLIC pedgait::sim PRIVATE Threads::Threads
  $<BUILD_INTERFACE:pedgait_warnings>)
set_target_properties(pedgait_baselines PROPERTIES EXPORT_NAME baselines POSITION_INDEPENDENT_CODE ON)
