# Tests of the analysis layer (runtime/include/tripodyn/analysis, leg_ik.hpp,
# contact_ik.hpp) on the generated models.
tripodyn_add_test(test_analysis_leg_ik
  SOURCES test_leg_ik.cpp
  LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_tripod15 Eigen3::Eigen)
target_compile_options(test_analysis_leg_ik PRIVATE -Wall -Wextra)
set_tests_properties(test_analysis_leg_ik PROPERTIES LABELS analysis TIMEOUT 120)
