# The hybrid simulator (runtime/include/tripodyn/hybrid): closed-form cases
# on a ball (ball.hpp), tripod15 dropping and standing, leg3 landing, one kick-and-swing
# step and its periodic gait (tripodyn/gait), and runs between two reads of an
# allocation counter (this executable replaces the global operator new,
# which the other tests do not mind).
tripodyn_add_test(tripodyn_hybrid_tests
  SOURCES test_hybrid_ball.cpp test_hybrid_tripod15.cpp test_hybrid_kick_and_swing.cpp test_hybrid_gait.cpp test_hybrid_friction_gait.cpp test_hybrid_models.cpp
          test_hybrid_no_allocation.cpp
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait tripodyn_model_leg3)
target_compile_options(tripodyn_hybrid_tests PRIVATE -Wall -Wextra)
target_include_directories(tripodyn_hybrid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tripodyn_hybrid_tests PROPERTIES LABELS runtime TIMEOUT 120)

# The gait's feasibility along its orbit (tripodyn/gait/gait_feasibility.hpp), tripod15 and tripod15_rt
# (the prototype): the fixed points take a few seconds each.
tripodyn_add_test(tripodyn_gait_feasibility_tests
  SOURCES test_gait_feasibility.cpp
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait tripodyn_model_tripod15_rt_gait)
target_compile_options(tripodyn_gait_feasibility_tests PRIVATE -Wall -Wextra)
set_tests_properties(tripodyn_gait_feasibility_tests PROPERTIES LABELS runtime TIMEOUT 300)

# Walking (tripodyn/gait/walk.hpp) and the step-to-step correction (gait/step_feedback.hpp):
# a few dozen kick-and-swing steps, the gait's fixed point found once.
tripodyn_add_test(tripodyn_gait_walk_tests
  SOURCES test_gait_walk.cpp
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait)
target_compile_options(tripodyn_gait_walk_tests PRIVATE -Wall -Wextra)
set_tests_properties(tripodyn_gait_walk_tests PROPERTIES LABELS runtime TIMEOUT 300)

# The travelling gait (tripodyn/gait/travelling_gait.hpp): a period-3 orbit solved with its landing offsets,
# walked 30 steps.
tripodyn_add_test(tripodyn_travelling_gait_tests
  SOURCES test_travelling_gait.cpp
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait)
target_compile_options(tripodyn_travelling_gait_tests PRIVATE -Wall -Wextra)
set_tests_properties(tripodyn_travelling_gait_tests PROPERTIES LABELS runtime TIMEOUT 300)

# The travelling gait's Newton Jacobian from the variational equations (gait/travelling_gait_jacobian.hpp)
# against the central differences of its equations, and the gait found with it against the gait found by
# differences.
tripodyn_add_test(tripodyn_travelling_gait_jacobian_tests
  SOURCES test_travelling_gait_jacobian.cpp
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait)
target_compile_options(tripodyn_travelling_gait_jacobian_tests PRIVATE -Wall -Wextra)
set_tests_properties(tripodyn_travelling_gait_jacobian_tests PROPERTIES LABELS runtime TIMEOUT 300)

# DP of the gait's return map from the variational equations (tripodyn/gait/gait_step_jacobian.hpp) against
# central differences of the map, tripod15 and the prototype (tripod15_rt); the linearisations it is built of.
tripodyn_add_test(tripodyn_gait_variational_tests
  SOURCES test_gait_variational.cpp
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait tripodyn_model_tripod15_rt_gait)
target_compile_options(tripodyn_gait_variational_tests PRIVATE -Wall -Wextra)
set_tests_properties(tripodyn_gait_variational_tests PROPERTIES LABELS runtime TIMEOUT 300)
