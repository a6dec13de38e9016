# Tests of the analysis layer (runtime/include/tripodyn/analysis, leg_ik.hpp,
# contact_ik.hpp) on the generated models, and of `tripodyn torques`.
set(TRIPODYN_ANALYSIS_LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_tripod15
    tripodyn_model_tripod15_rt Eigen3::Eigen)

tripodyn_add_test(test_analysis_leg_ik
  SOURCES test_leg_ik.cpp
  LIBS ${TRIPODYN_ANALYSIS_LIBS})
# Newton for square systems: fixed points with a parameter as an unknown, against closed forms.
tripodyn_add_test(test_analysis_fixed_point_newton
  SOURCES test_fixed_point_newton.cpp
  LIBS tripodyn_runtime Eigen3::Eigen)
tripodyn_add_test(test_analysis_three_leg_stance
  SOURCES test_support_triangle.cpp test_three_leg_stance.cpp test_prototype_stance.cpp test_kick_torques.cpp
  LIBS ${TRIPODYN_ANALYSIS_LIBS})
# The two-leg-stance analyses: reduced dynamics vs the full model, the
# integral of motion, equilibria, the critical push.
tripodyn_add_test(test_analysis_two_leg_stance
  SOURCES test_reduced_dynamics.cpp test_integral_of_motion.cpp test_equilibria.cpp test_push.cpp test_balance_constraint.cpp test_regular_balance_curve.cpp test_phase_portrait_study.cpp
  LIBS tripodyn_runtime tripodyn_model_pendulum2 tripodyn_model_semisimple Eigen3::Eigen Boost::headers)
foreach(t test_analysis_leg_ik test_analysis_three_leg_stance test_analysis_two_leg_stance)
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  set_tests_properties(${t} PROPERTIES LABELS analysis TIMEOUT 120)
endforeach()
if(TARGET tripodyn)
  tripodyn_add_cli_test(test_analysis_torques_cli
    SOURCES test_torques_cli.cpp
    LIBS nlohmann_json::nlohmann_json
    TIMEOUT 120 LABELS analysis)
  # push, phase-portrait and reproduce: the JSON contracts and bad input
  tripodyn_add_cli_test(test_analysis_cli
    SOURCES test_analysis_cli.cpp
    LIBS nlohmann_json::nlohmann_json tripodyn_model_semisimple Eigen3::Eigen Boost::headers
    TIMEOUT 300 LABELS analysis)
endif()
