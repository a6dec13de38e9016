# Tests of the runtime (runtime/include/tripodyn) on the *generated* models
# (generated/*.hpp): forward and constrained dynamics, passive simulation,
# impacts and the outcomes of thesis Table 3.8. See docs/impacts.md.
set(TRIPODYN_RUNTIME_MODEL_LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_pendulum2
    tripodyn_model_tripod15 tripodyn_model_tripod12 tripodyn_model_semisimple Eigen3::Eigen)

tripodyn_add_test(test_runtime_models_dynamics
  SOURCES test_forward_dynamics_models.cpp test_constrained_dynamics_models.cpp
  LIBS ${TRIPODYN_RUNTIME_MODEL_LIBS})
tripodyn_add_test(test_runtime_models_simulate
  SOURCES test_simulate_models.cpp
  LIBS ${TRIPODYN_RUNTIME_MODEL_LIBS})
tripodyn_add_test(test_runtime_models_impact
  SOURCES test_impact_models.cpp test_table_3_8_models.cpp
  LIBS ${TRIPODYN_RUNTIME_MODEL_LIBS})

foreach(t test_runtime_models_dynamics test_runtime_models_simulate test_runtime_models_impact)
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  set_tests_properties(${t} PROPERTIES LABELS runtime_models TIMEOUT 120)
endforeach()
