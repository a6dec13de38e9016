# URDF in and out (tripodyn-gen --from-urdf / --to-urdf):
#   test_urdf_conversions  round trips YAML -> URDF -> YAML on the bundled
#                          models, a slanted-axis URDF against KDL, errors
#   test_urdf_prototype    models/prototype.urdf imported and compiled, against
#                          tripod15 generated with SET of the prototype's
#                          numbers and against KDL built from urdfdom
#   test_urdf_odd_arm      tests/urdf/odd_arm.urdf imported and compiled: the
#                          gathered form of M::trig (revolute coordinates
#                          not consecutive) and its dynamics against KDL
tripodyn_add_test(test_urdf_conversions
  SOURCES test_urdf_conversions.cpp
  LIBS tripodyn_gen_lib tripodyn_kdl_peer urdfdom::urdfdom_model)
target_compile_definitions(test_urdf_conversions PRIVATE TRIPODYN_GEN_EXE="$<TARGET_FILE:tripodyn-gen>")
add_dependencies(test_urdf_conversions tripodyn-gen)

# The URDF imported at build time, then generated like any model file.
set(prototype_yaml ${CMAKE_CURRENT_BINARY_DIR}/prototype.yaml)
add_custom_command(
  OUTPUT ${prototype_yaml}
  COMMAND tripodyn::tripodyn-gen --from-urdf ${PROJECT_SOURCE_DIR}/models/prototype.urdf --floating-base -o ${prototype_yaml}
  DEPENDS ${PROJECT_SOURCE_DIR}/models/prototype.urdf tripodyn-gen
  COMMENT "tripodyn-gen: importing models/prototype.urdf"
  VERBATIM)
tripodyn_add_model(urdf_prototype_dynamics MODEL ${prototype_yaml} NAME prototype
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/prototype)
tripodyn_add_model(tripod15_prototype_numbers MODEL ${PROJECT_SOURCE_DIR}/models/tripod15.yaml
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/tripod15_prototype_numbers
  SET M=3 d1=0.04 d2=0.2 d3=0.2)
tripodyn_add_test(test_urdf_prototype
  SOURCES test_urdf_prototype.cpp
  LIBS urdf_prototype_dynamics tripod15_prototype_numbers tripodyn_kdl_peer urdfdom::urdfdom_model)

# A model whose revolute coordinates are not consecutive (M::trig gathers them).
set(odd_arm_yaml ${CMAKE_CURRENT_BINARY_DIR}/odd_arm.yaml)
add_custom_command(
  OUTPUT ${odd_arm_yaml}
  COMMAND tripodyn::tripodyn-gen --from-urdf ${CMAKE_CURRENT_SOURCE_DIR}/odd_arm.urdf -o ${odd_arm_yaml}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/odd_arm.urdf tripodyn-gen
  COMMENT "tripodyn-gen: importing tests/urdf/odd_arm.urdf"
  VERBATIM)
tripodyn_add_model(urdf_odd_arm_dynamics MODEL ${odd_arm_yaml} NAME odd_arm
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/odd_arm)
tripodyn_add_test(test_urdf_odd_arm
  SOURCES test_urdf_odd_arm.cpp
  LIBS urdf_odd_arm_dynamics tripodyn_kdl_peer urdfdom::urdfdom_model)
