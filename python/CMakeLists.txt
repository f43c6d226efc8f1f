# The Python module `usvplan` (pybind11, built against /usr/bin/python3 with Debian's NumPy).
pybind11_add_module(usvplan_python MODULE usvplan_module.cpp)
set_target_properties(usvplan_python PROPERTIES OUTPUT_NAME usvplan
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(usvplan_python PRIVATE usvplan usvplan_options)
# Installed beside the interpreter's other modules: `cmake --install build` then `import usvplan`.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib', vars={'platbase': '${CMAKE_INSTALL_PREFIX}', 'base': '${CMAKE_INSTALL_PREFIX}'}))"
  OUTPUT_VARIABLE USVPLAN_PY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS usvplan_python LIBRARY DESTINATION ${USVPLAN_PY_SITE})
if(USVPLAN_BUILD_TESTS)
  add_test(NAME python_suite
    COMMAND ${Python3_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/python
      --usvplan-cli $<TARGET_FILE:usvplan_cli> --basetemp ${PROJECT_BINARY_DIR}/pytest-tmp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_suite PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
endif()
