# Browser viewer and live server (issue 5): app/viewer.cpp, app/serve.cpp.
# Included by app/CMakeLists.txt after the pedgait_cli target is defined.

# the built viewer (npm ci && npm run build in viewer/), and where `install` puts it
set(PEDGAIT_VIEWER_BUILT_HTML ${PROJECT_SOURCE_DIR}/viewer/dist/index.html)
set(PEDGAIT_VIEWER_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/pedgait/viewer)
target_compile_definitions(pedgait_cli PUBLIC
  PEDGAIT_VIEWER_HTML="${PEDGAIT_VIEWER_BUILT_HTML}"
  PEDGAIT_VIEWER_INSTALLED_HTML="${CMAKE_INSTALL_FULL_DATADIR}/pedgait/viewer/index.html")
install(FILES ${PEDGAIT_VIEWER_BUILT_HTML} DESTINATION ${PEDGAIT_VIEWER_INSTALL_DIR} OPTIONAL)

# `pedgait serve` needs cpp-httplib (Debian: libcpp-httplib-dev); without it the command only
# says so
find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CPP_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
endif()
if(CPP_HTTPLIB_FOUND)
  target_link_libraries(pedgait_cli PUBLIC PkgConfig::CPP_HTTPLIB Threads::Threads)
  target_compile_definitions(pedgait_cli PUBLIC PEDGAIT_HAVE_HTTPLIB=1)
else()
  message(WARNING "cpp-httplib not found (apt-get install libcpp-httplib-dev): "
    "`pedgait serve` will be unavailable")
  target_compile_definitions(pedgait_cli PUBLIC PEDGAIT_HAVE_HTTPLIB=0)
endif()
