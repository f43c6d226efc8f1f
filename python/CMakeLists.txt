# The Python module `usvplan` (pybind11, built against /usr/bin/python3 with Debian's NumPy).
pybind11_add_module(usvplan_python MODULE usvplan_module.cpp)
set_target_properties(usvplan_python PROPERTIES OUTPUT_NAME usvplan
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(usvplan_python PRIVATE usvplan usvplan_options)
# Installed where Debian puts Python packages, relative to the install prefix:
# <prefix>/lib/python3/dist-packages. With the prefix /usr (the Debian package, or
# `cmake --install build --prefix /usr`) /usr/bin/python3 finds it as it is; under any other
# prefix add <prefix>/lib/python3/dist-packages to PYTHONPATH (docs/install.md), or set
# USVPLAN_PYTHON_INSTALL_DIR (e.g. lib/python3.11/dist-packages, which Debian's interpreter
# searches under /usr/local).
set(USVPLAN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where the Python module goes, relative to the install prefix")
# The module finds libusvplan relative to itself, under any prefix.
file(RELATIVE_PATH _usvplan_py_to_lib /_/${USVPLAN_PYTHON_INSTALL_DIR} /_/${CMAKE_INSTALL_LIBDIR})
set_target_properties(usvplan_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_usvplan_py_to_lib}")
install(TARGETS usvplan_python LIBRARY DESTINATION ${USVPLAN_PYTHON_INSTALL_DIR})
if(USVPLAN_BUILD_TESTS)
  add_test(NAME python_suite
    COMMAND ${Python3_EXECUTABLE} -m pytest -q ${PROJECT_SOURCE_DIR}/tests/python
      --usvplan-cli $<TARGET_FILE:usvplan_cli> --basetemp ${PROJECT_BINARY_DIR}/pytest-tmp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_suite PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
endif()
