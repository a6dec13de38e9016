# Catch2 v2 test suite. One executable per area; `ctest` runs them all.
# Catch2's main and the tests' dense linear algebra (support/dense_linear_algebra.hpp), compiled once.
add_library(tripodyn_catch_main STATIC catch_main.cpp support/dense_linear_algebra.cpp)
target_link_libraries(tripodyn_catch_main PUBLIC Catch2::Catch2 Eigen3::Eigen)
target_include_directories(tripodyn_catch_main PUBLIC support)

# The tests' own code is compiled at -O1: it calls the model libraries and
# the runtime, whose code is compiled as users compile it (-O3 in Release),
# and -O1 halves the compile time of a test file (about 29 -> 17 s for
# test_dynamics_derivatives.cpp) while the suite still runs in about a
# minute. Empty: the build type's flags.
set(TRIPODYN_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimisation flag of the test executables' own sources")
target_compile_options(tripodyn_catch_main PRIVATE ${TRIPODYN_TEST_OPTIMIZATION})

# Catch2, Eigen and the standard headers most tests include, parsed once for
# all the tests: one precompiled header (GCC; about 2 s of CPU a test file).
# Clang refuses a precompiled header made with other -D options, which the
# tests have, so a clang build parses the headers in every file as before.
set(TRIPODYN_TEST_PCH OFF)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(TRIPODYN_TEST_PCH ON)
  add_library(tripodyn_test_pch OBJECT test_pch.cpp)
  target_link_libraries(tripodyn_test_pch PRIVATE Catch2::Catch2 Eigen3::Eigen)
  target_compile_options(tripodyn_test_pch PRIVATE ${TRIPODYN_TEST_OPTIMIZATION})
  target_precompile_headers(tripodyn_test_pch PRIVATE
    <catch2/catch.hpp> <Eigen/Dense> <algorithm> <array> <cmath> <cstdint> <cstdio> <filesystem> <fstream>
    <limits> <random> <sstream> <string> <vector>)
endif()

# tripodyn_test_executable(<name> SOURCES <files...> LIBS <targets...>): a Catch2 executable, not yet a test.
function(tripodyn_test_executable name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tripodyn_catch_main Eigen3::Eigen ${T_LIBS})
  target_compile_options(${name} PRIVATE ${TRIPODYN_TEST_OPTIMIZATION})
  if(TRIPODYN_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM tripodyn_test_pch)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/tests/support)
endfunction()

# tripodyn_add_test(<name> SOURCES <files...> LIBS <targets...>): one executable, one ctest test.
function(tripodyn_add_test name)
  tripodyn_test_executable(${name} ${ARGN})
  add_test(NAME ${name} COMMAND ${name} --use-colour no)
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# tripodyn_add_test_suite(<executable> [CLI] LIBS <targets...>
#   PART <test> SOURCES <files...> [TIMEOUT <s>] [LABELS <labels...>]
#   PART ...)
# Several test files in one executable, compiled as one unity unit: the
# runtime's templates, Eigen's and Catch2's code they instantiate are
# compiled once, not once a file (a quarter to a half of the files' CPU). Each file's
# code is therefore in a namespace named after the file. Each PART is one
# ctest test, which runs its files' test cases (Catch2's file names as tags,
# `-#`), so that ctest still runs them in parallel with their own timeouts;
# <executable>_parts_cover_all checks that every test case is in a part.
# CLI: the tests run the `tripodyn` program, whose path they get as TRIPODYN_EXE.
function(tripodyn_add_test_suite exe)
  set(libs "")
  set(sources "")
  set(parts "")
  set(cli OFF)
  set(mode "")
  foreach(arg ${ARGN})
    if(arg STREQUAL "CLI")
      set(cli ON)
    elseif(arg MATCHES "^(LIBS|PART|SOURCES|TIMEOUT|LABELS)$")
      set(mode ${arg})
    elseif(mode STREQUAL "LIBS")
      list(APPEND libs ${arg})
    elseif(mode STREQUAL "PART")
      set(part ${arg})
      list(APPEND parts ${part})
      set(part_${part}_files "")
      set(part_${part}_timeout 120)
      set(part_${part}_labels "")
    elseif(mode STREQUAL "SOURCES")
      list(APPEND sources ${arg})
      get_filename_component(stem ${arg} NAME_WE)
      list(APPEND part_${part}_files "[#${stem}]~[.]")  # hidden test cases ([.]) only when asked for
    elseif(mode STREQUAL "TIMEOUT")
      set(part_${part}_timeout ${arg})
    elseif(mode STREQUAL "LABELS")
      list(APPEND part_${part}_labels ${arg})
    endif()
  endforeach()
  tripodyn_test_executable(${exe} SOURCES ${sources} LIBS ${libs})
  set_target_properties(${exe} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(cli)
    target_compile_definitions(${exe} PRIVATE TRIPODYN_EXE="$<TARGET_FILE:tripodyn>")
    add_dependencies(${exe} tripodyn)
  endif()
  set(all_parts "")
  foreach(part ${parts})
    string(JOIN "," filter ${part_${part}_files})
    list(APPEND all_parts ${filter})
    add_test(NAME ${part} COMMAND ${exe} "-#" "${filter}" --use-colour no)
    set_tests_properties(${part} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT ${part_${part}_timeout})
    if(part_${part}_labels)
      set_tests_properties(${part} PROPERTIES LABELS "${part_${part}_labels}")
    endif()
  endforeach()
  string(JOIN "," all_parts ${all_parts})
  add_test(NAME ${exe}_parts_cover_all
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/suite_parts_cover.sh $<TARGET_FILE:${exe}> "${all_parts}")
endfunction()

foreach(area generator runtime hybrid peers models runtime_models analysis cli urdf controller package cmake python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
