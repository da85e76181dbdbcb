include(GoogleTest)

# One test executable per test file; each file tests one source file.
function(pedgait_add_tests dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main pedgait_warnings)
    # helpers shared by the tests of every folder (temp_file.hpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE PEDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
      PROPERTIES ENVIRONMENT "PEDGAIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endfunction()

pedgait_add_tests(core pedgait::pedgait)
pedgait_add_tests(sim pedgait::sim nlohmann_json::nlohmann_json)
if(TARGET pedgait_baselines)
  pedgait_add_tests(baselines pedgait_baselines pedgait::sim nlohmann_json::nlohmann_json)
endif()
if(TARGET pedgait_sim_ode)
  pedgait_add_tests(ode pedgait_sim_ode pedgait::sim)
endif()
if(TARGET pedgait_cli)
  pedgait_add_tests(app pedgait_cli)
endif()

# the tool itself: a standard output that cannot be written is an error (app/main.cpp)
if(TARGET pedgait_tool)
  add_test(NAME cli_full_standard_output
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/full_stdout_test.sh $<TARGET_FILE:pedgait_tool>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_full_standard_output PROPERTIES SKIP_RETURN_CODE 77)
endif()

# `pedgait serve` under the attacks of issue 11 (tests/app/serve_test.mjs: node's test runner, no
# npm packages), when the tool has the server and node is installed
find_program(PEDGAIT_NODE node)
if(TARGET pedgait_tool AND PEDGAIT_NODE)
  get_target_property(cli_definitions pedgait_cli INTERFACE_COMPILE_DEFINITIONS)
  if("PEDGAIT_HAVE_HTTPLIB=1" IN_LIST cli_definitions)
    add_test(NAME serve_attacks
      COMMAND ${PEDGAIT_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/app/serve_test.mjs)
    # threads that start late, preloaded into the server by one test (a race shown every time)
    add_library(slow_thread_start MODULE app/slow_thread_start.cpp)
    target_link_libraries(slow_thread_start PRIVATE ${CMAKE_DL_LIBS})
    set_tests_properties(serve_attacks PROPERTIES LABELS serve TIMEOUT 180
      ENVIRONMENT "PEDGAIT_BIN=$<TARGET_FILE:pedgait_tool>;PEDGAIT_SANITIZED=$<BOOL:${PEDGAIT_SANITIZE}>;PEDGAIT_SLOW_THREADS=$<TARGET_FILE:slow_thread_start>")
  endif()
endif()
