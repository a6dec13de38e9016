# The CMake function tripodyn_add_model: two models of one name are refused
# with a message naming the clash (configures a small project, builds nothing).
add_test(NAME tripodyn_cmake_model_name_clash
  COMMAND ${CMAKE_COMMAND} -DTRIPODYN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/model_name_clash -P ${CMAKE_CURRENT_SOURCE_DIR}/check_model_name_clash.cmake)
set_tests_properties(tripodyn_cmake_model_name_clash PROPERTIES TIMEOUT 120)
