# The Python bindings' tests (pytest, with the interpreter the modules were
# built for), on the build tree's package, the CLI as the reference.
if(TRIPODYN_BUILD_PYTHON)
  add_test(NAME tripodyn_python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(tripodyn_python_tests PROPERTIES
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    LABELS python
    COST 60  # started first by a fresh build's ctest (tests/package/CMakeLists.txt)
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TRIPODYN_CLI=$<TARGET_FILE:tripodyn>;PYTHONDONTWRITEBYTECODE=1")
endif()
