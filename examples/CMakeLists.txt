# Examples, numbered by what they teach; each is built and run in CI (as a ctest).
file(GLOB examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${examples})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE pedgait::pedgait pedgait_warnings)
  add_test(NAME example_${name} COMMAND example_${name})
endforeach()
