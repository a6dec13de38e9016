# Examples, built two ways with the same file: as part of tripodyn's build,
# and as a project of their own against an installed tripodyn
# (cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>; the
# package test does that).
cmake_minimum_required(VERSION 3.25)
project(tripodyn_examples LANGUAGES CXX)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(tripodyn 0.1 CONFIG REQUIRED)
endif()

# arm2 is the README's tour: a model file of its own, generated into the build folder.
tripodyn_add_model(arm2_dynamics MODEL ${CMAKE_CURRENT_SOURCE_DIR}/arm2/arm2.yaml)
add_executable(example_arm2 arm2/main.cpp)
target_link_libraries(example_arm2 PRIVATE arm2_dynamics tripodyn::runtime)

