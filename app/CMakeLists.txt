find_package(CLI11 REQUIRED)

# Everything of the tool but main(), as objects so that every command's registration is linked.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pedgait_cli OBJECT ${cli_sources})
# also linked into the Python module
set_target_properties(pedgait_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(pedgait_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedgait_cli PUBLIC pedgait::sim CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE pedgait_warnings)
target_compile_definitions(pedgait_cli PUBLIC
  PEDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PEDGAIT_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/pedgait")
# one macro per optional part, the name the part's own target gives (PEDGAIT_HAVE_SIM_ODE)
foreach(part baselines sim_ode)
  if(TARGET pedgait_${part})
    target_link_libraries(pedgait_cli PUBLIC pedgait_${part})
    string(TOUPPER ${part} upper)
    target_compile_definitions(pedgait_cli PUBLIC PEDGAIT_HAVE_${upper}=1)
  endif()
endforeach()

add_executable(pedgait_tool main.cpp)
set_target_properties(pedgait_tool PROPERTIES OUTPUT_NAME pedgait)
target_link_libraries(pedgait_tool PRIVATE pedgait_cli pedgait_warnings)
install(TARGETS pedgait_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- viewer and live server (issue: browser viewer) add their settings below this line
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/viewer.cmake)
endif()
