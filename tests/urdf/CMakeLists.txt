# URDF in and out (tripodyn-gen --from-urdf / --to-urdf):
#   test_urdf_conversions  round trips YAML -> URDF -> YAML on the bundled
#                          models, a slanted-axis URDF against KDL, errors
#   test_urdf_import_checks  lab_habits.urdf against KDL; invalid numbers,
#                          hostile XML, names, limits, gravity kept: errors
#   test_urdf_robots       robots/*.urdf imported, compiled, against KDL
#   test_urdf_prototype    models/prototype.urdf imported and compiled, against
#                          tripod15 generated with SET of the prototype's
#                          numbers and against KDL built from urdfdom
#   test_urdf_odd_arm      tests/urdf/odd_arm.urdf imported and compiled: the
#                          gathered form of M::trig (revolute coordinates
#                          not consecutive) and its dynamics against KDL


# tripodyn_import_urdf(<target> URDF <file> NAME <model> [FLOATING_BASE] [FUNCTIONS f...]):
# the URDF imported at build time (tripodyn-gen --from-urdf), then generated
# like any model file into a library <target>; FUNCTIONS becomes the model
# file's functions: list.
function(tripodyn_import_urdf target)
  cmake_parse_arguments(U "FLOATING_BASE" "URDF;NAME" "FUNCTIONS" ${ARGN})
  set(yaml ${CMAKE_CURRENT_BINARY_DIR}/${U_NAME}.yaml)
  set(floating "")
  if(U_FLOATING_BASE)
    set(floating --floating-base)
  endif()
  if(U_FUNCTIONS)
    string(REPLACE ";" "," list "${U_FUNCTIONS}")
    list(APPEND floating --functions ${list})
  endif()
  file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${U_URDF})
  add_custom_command(
    OUTPUT ${yaml}
    COMMAND tripodyn::tripodyn-gen --from-urdf ${U_URDF} ${floating} -o ${yaml}
    DEPENDS ${U_URDF} tripodyn-gen
    COMMENT "tripodyn-gen: importing ${shown}"
    VERBATIM)
  tripodyn_add_model(${target} MODEL ${yaml} NAME ${U_NAME} OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${U_NAME})
endfunction()

tripodyn_import_urdf(urdf_prototype_dynamics URDF ${PROJECT_SOURCE_DIR}/models/prototype.urdf NAME prototype FLOATING_BASE)
tripodyn_add_model(tripod15_prototype_numbers MODEL ${PROJECT_SOURCE_DIR}/models/tripod15.yaml
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/tripod15_prototype_numbers
  SET M=3 d1=0.04 d2=0.2 d3=0.2)

# A model whose revolute coordinates are not consecutive (M::trig gathers them).
tripodyn_import_urdf(urdf_odd_arm_dynamics URDF ${CMAKE_CURRENT_SOURCE_DIR}/odd_arm.urdf NAME odd_arm)

# Real robots (robots/, BSD-3, see robots/README.md), imported, generated,
# compiled and compared with KDL at random states (test_urdf_robots). panda,
# solo and hyq generate only what the runtime's algorithms use (no
# derivatives), compiled at -O1: these libraries are only for comparing
# numbers, not for timing. romeo (37 coordinates) is generated with every
# function and compiled at -O3 as a user would: its longest functions are
# written in parts (tripodyn-gen --split-above), which keeps it within about
# 45 s of CPU and 450 MB (docs/build-time.md).
set(TRIPODYN_RUNTIME_FUNCTIONS mass_matrix coriolis_matrix coriolis_vector gravity nonlinear_effects inverse_dynamics
    kinetic_energy potential_energy contact_position contact_jacobian contact_jdot_qd)
set(robots ${CMAKE_CURRENT_SOURCE_DIR}/robots)
tripodyn_import_urdf(urdf_double_pendulum URDF ${robots}/double_pendulum.urdf NAME n2dof_planar)
tripodyn_import_urdf(urdf_panda URDF ${robots}/panda.urdf NAME panda FUNCTIONS ${TRIPODYN_RUNTIME_FUNCTIONS})
tripodyn_import_urdf(urdf_solo12 URDF ${robots}/solo12.urdf NAME solo FLOATING_BASE FUNCTIONS ${TRIPODYN_RUNTIME_FUNCTIONS})
tripodyn_import_urdf(urdf_hyq URDF ${robots}/hyq_no_sensors.urdf NAME hyq FLOATING_BASE FUNCTIONS ${TRIPODYN_RUNTIME_FUNCTIONS})
tripodyn_import_urdf(urdf_romeo URDF ${robots}/romeo_small.urdf NAME romeo FLOATING_BASE)
foreach(lib urdf_panda urdf_solo12 urdf_hyq)
  target_compile_options(${lib} PRIVATE -O1)
endforeach()

# One executable, one ctest test per part (tripodyn_add_test_suite).
tripodyn_add_test_suite(test_urdf
  LIBS tripodyn_gen_lib tripodyn_kdl_peer urdfdom::urdfdom_model tripodyn_runtime
       urdf_prototype_dynamics tripod15_prototype_numbers urdf_odd_arm_dynamics
       urdf_double_pendulum urdf_panda urdf_solo12 urdf_hyq urdf_romeo
  PART test_urdf_import_checks SOURCES test_urdf_import_checks.cpp
  PART test_urdf_conversions SOURCES test_urdf_conversions.cpp
  PART test_urdf_prototype SOURCES test_urdf_prototype.cpp
  PART test_urdf_odd_arm SOURCES test_urdf_odd_arm.cpp
  PART test_urdf_robots SOURCES test_urdf_robots.cpp)
target_compile_definitions(test_urdf PRIVATE TRIPODYN_GEN_EXE="$<TARGET_FILE:tripodyn-gen>"
  TRIPODYN_ROMEO_SOURCE="${CMAKE_CURRENT_BINARY_DIR}/romeo/romeo.cpp")
add_dependencies(test_urdf tripodyn-gen)
