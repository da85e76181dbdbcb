# The Python module `pedgait` (docs/python.md): pybind11 and NumPy from Debian, for Debian's
# /usr/bin/python3. From the build tree: PYTHONPATH=build/python; installed under
# PREFIX/lib/python3/dist-packages/pedgait/.
set(PEDGAIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/pedgait)
pybind11_add_module(pedgait_python MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(pedgait_python PRIVATE pedgait_cli pedgait_warnings)
target_compile_definitions(pedgait_python PRIVATE PEDGAIT_VERSION="${PROJECT_VERSION}")
set_target_properties(pedgait_python PROPERTIES OUTPUT_NAME _pedgait
  LIBRARY_OUTPUT_DIRECTORY ${PEDGAIT_PYTHON_DIR})

# the package's Python files next to the extension
set(pedgait_python_files __init__.py __init__.pyi py.typed)
foreach(f ${pedgait_python_files})
  add_custom_command(TARGET pedgait_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/pedgait/${f}
      ${PEDGAIT_PYTHON_DIR}/${f})
  list(APPEND pedgait_python_installed ${CMAKE_CURRENT_SOURCE_DIR}/pedgait/${f})
endforeach()

set(PEDGAIT_PYTHON_INSTALL_DIR lib/python3/dist-packages/pedgait)
install(TARGETS pedgait_python LIBRARY DESTINATION ${PEDGAIT_PYTHON_INSTALL_DIR})
install(FILES ${pedgait_python_installed} DESTINATION ${PEDGAIT_PYTHON_INSTALL_DIR})

# tests/python (pytest), against the C++ tool's own runs
if(PEDGAIT_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
    RESULT_VARIABLE pedgait_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(pedgait_pytest_missing)
    message(WARNING "pytest or NumPy missing for ${Python_EXECUTABLE} (apt-get install "
      "python3-pytest python3-numpy): the Python tests will not run")
  else()
    add_test(NAME python_module
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
        ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_module PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PEDGAIT_BIN=$<TARGET_FILE:pedgait_tool>;PEDGAIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  endif()
endif()
