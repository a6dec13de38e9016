# Examples. arm2 is the README's tour: a model file of its own, generated
# into the build folder by the same CMake function the bundled models use.
tripodyn_add_model(arm2_dynamics MODEL ${CMAKE_CURRENT_SOURCE_DIR}/arm2/arm2.yaml)
add_executable(example_arm2 arm2/main.cpp)
target_link_libraries(example_arm2 PRIVATE arm2_dynamics tripodyn_runtime)
