# Catch2 v2 test suite. One executable per area; `ctest` runs them all.
add_library(tripodyn_catch_main STATIC catch_main.cpp)
target_link_libraries(tripodyn_catch_main PUBLIC Catch2::Catch2)

# tripodyn_add_test(<name> SOURCES <files...> LIBS <targets...>)
function(tripodyn_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tripodyn_catch_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/tests/support)
  add_test(NAME ${name} COMMAND ${name} --use-colour no)
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

foreach(area generator runtime peers models runtime_models analysis cli urdf controller package cmake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
