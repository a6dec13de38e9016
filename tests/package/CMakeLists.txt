# The installed package, used the way another project uses it, with the
# README's snippets run as written (install_and_rebuild.sh says how).
# Labelled `package` (slow: a minute or two) so that `ctest -LE package`
# skips it; CI runs it.
add_test(NAME tripodyn_package_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_rebuild.sh
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER}
          "$<$<BOOL:${TRIPODYN_BUILD_PYTHON}>:${Python3_EXECUTABLE}>")
# COST: a fresh build's ctest, which has no timings of its own yet, starts the longest tests first
set_tests_properties(tripodyn_package_test PROPERTIES LABELS "package;slow" TIMEOUT 900 COST 60)
