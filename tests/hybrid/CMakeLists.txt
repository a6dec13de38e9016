# The hybrid simulator (runtime/include/tripodyn/hybrid) and the gait (tripodyn/gait): one executable,
# one ctest test per part (tripodyn_add_test_suite). The executable replaces the global operator new
# (test_hybrid_no_allocation.cpp), which the other tests do not mind.
tripodyn_add_test_suite(tripodyn_hybrid_tests
  LIBS tripodyn_runtime tripodyn_model_tripod15_gait tripodyn_model_tripod15_rt_gait tripodyn_model_leg3
  # closed-form cases on a ball (ball.hpp), tripod15 dropping and standing, leg3 landing, one
  # kick-and-swing step and its periodic gait, and runs between two reads of an allocation counter
  PART tripodyn_hybrid_tests LABELS runtime TIMEOUT 120
    SOURCES test_hybrid_ball.cpp test_hybrid_tripod15.cpp test_hybrid_kick_and_swing.cpp test_hybrid_gait.cpp
            test_hybrid_friction_gait.cpp test_hybrid_models.cpp test_hybrid_no_allocation.cpp
  # the gait's feasibility along its orbit (gait/gait_feasibility.hpp), tripod15 and tripod15_rt (the
  # prototype): the fixed points take a few seconds each
  PART tripodyn_gait_feasibility_tests LABELS runtime TIMEOUT 300 SOURCES test_gait_feasibility.cpp
  # walking (gait/walk.hpp) and the step-to-step correction (gait/step_feedback.hpp): a few dozen
  # kick-and-swing steps, the gait's fixed point found once
  PART tripodyn_gait_walk_tests LABELS runtime TIMEOUT 300 SOURCES test_gait_walk.cpp
  # the travelling gait (gait/travelling_gait.hpp): a period-3 orbit solved with its landing offsets,
  # walked 30 steps
  PART tripodyn_travelling_gait_tests LABELS runtime TIMEOUT 300 SOURCES test_travelling_gait.cpp
  # the travelling gait's Newton Jacobian from the variational equations (gait/travelling_gait_jacobian.hpp)
  # against the central differences of its equations, and the gait found with it against the gait found
  # by differences
  PART tripodyn_travelling_gait_jacobian_tests LABELS runtime TIMEOUT 300 SOURCES test_travelling_gait_jacobian.cpp
  # DP of the gait's return map from the variational equations (gait/gait_step_jacobian.hpp) against
  # central differences of the map, tripod15 and the prototype (tripod15_rt); the linearisations it is
  # built of
  PART tripodyn_gait_variational_tests LABELS runtime TIMEOUT 300 SOURCES test_gait_variational.cpp)
target_compile_options(tripodyn_hybrid_tests PRIVATE -Wall -Wextra)
target_include_directories(tripodyn_hybrid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
