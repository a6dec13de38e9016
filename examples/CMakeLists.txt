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


# controller: computed-torque swing control of leg3, gravity compensation of
# tripod15 on three feet. Inside tripodyn's build the bundled models'
# libraries exist already; against the installed package they are
# generated from its model files.
if(TARGET tripodyn_model_leg3 AND TARGET tripodyn_model_tripod15)
  set(leg3_dynamics tripodyn_model_leg3)
  set(tripod15_dynamics tripodyn_model_tripod15)
  set(tripod15_gait tripodyn_model_tripod15_gait)
else()
  tripodyn_add_model(leg3_dynamics MODEL ${TRIPODYN_MODEL_DIR}/leg3.yaml)
  # GAIT: the kick-and-swing gait compiled once for tripod15, in tripod15_dynamics_gait
  tripodyn_add_model(tripod15_dynamics MODEL ${TRIPODYN_MODEL_DIR}/tripod15.yaml GAIT)
  set(leg3_dynamics leg3_dynamics)
  set(tripod15_dynamics tripod15_dynamics)
  set(tripod15_gait tripod15_dynamics_gait)
endif()
add_library(example_swing_leg_controller INTERFACE)
target_include_directories(example_swing_leg_controller INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/controller)
target_link_libraries(example_swing_leg_controller INTERFACE ${leg3_dynamics} tripodyn::runtime)
add_library(example_controllers INTERFACE)
target_link_libraries(example_controllers INTERFACE example_swing_leg_controller ${tripod15_dynamics})
add_executable(example_swing_leg controller/swing_leg_main.cpp)
target_link_libraries(example_swing_leg PRIVATE example_swing_leg_controller)
add_executable(example_tripod_gravity controller/tripod_gravity_main.cpp)
target_link_libraries(example_tripod_gravity PRIVATE example_controllers)

# kick_and_swing: one kick-and-swing step of tripod15 in the hybrid simulator (thesis §3.2).
add_executable(example_kick_and_swing kick_and_swing/main.cpp)
target_link_libraries(example_kick_and_swing PRIVATE ${tripod15_gait})
# ... and the periodic gait of such steps: the return map's fixed point and Floquet multipliers.
add_executable(example_kick_and_swing_gait kick_and_swing/gait_main.cpp)
target_link_libraries(example_kick_and_swing_gait PRIVATE ${tripod15_gait})
