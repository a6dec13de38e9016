# Tests of the analysis layer (runtime/include/tripodyn/analysis, leg_ik.hpp, contact_ik.hpp) on the
# generated models: one executable, one ctest test per part (tripodyn_add_test_suite).
tripodyn_add_test_suite(test_analysis
  LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_tripod15 tripodyn_model_tripod15_rt
       tripodyn_model_pendulum2 tripodyn_model_semisimple Eigen3::Eigen Boost::headers
  PART test_analysis_leg_ik LABELS analysis SOURCES test_leg_ik.cpp
  # Newton for square systems: fixed points with a parameter as an unknown, against closed forms
  PART test_analysis_fixed_point_newton SOURCES test_fixed_point_newton.cpp
  PART test_analysis_three_leg_stance LABELS analysis
    SOURCES test_support_triangle.cpp test_three_leg_stance.cpp test_prototype_stance.cpp test_kick_torques.cpp
  # the two-leg-stance analyses: reduced dynamics vs the full model, the integral of motion, equilibria,
  # the critical push
  PART test_analysis_two_leg_stance LABELS analysis
    SOURCES test_reduced_dynamics.cpp test_integral_of_motion.cpp test_equilibria.cpp test_push.cpp
            test_balance_constraint.cpp test_regular_balance_curve.cpp test_phase_portrait_study.cpp)
target_compile_options(test_analysis PRIVATE -Wall -Wextra)
if(TARGET tripodyn)
  # `tripodyn torques`; push, phase-portrait and reproduce: the JSON contracts and bad input
  tripodyn_add_test_suite(test_analysis_cli CLI
    LIBS nlohmann_json::nlohmann_json tripodyn_model_semisimple Eigen3::Eigen Boost::headers
    PART test_analysis_torques_cli LABELS analysis TIMEOUT 120 SOURCES test_torques_cli.cpp
    PART test_analysis_cli LABELS analysis TIMEOUT 300 SOURCES test_analysis_cli.cpp)
  target_compile_options(test_analysis_cli PRIVATE -Wall -Wextra)
endif()
