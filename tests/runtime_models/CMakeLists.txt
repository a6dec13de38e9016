# Tests of the runtime (runtime/include/tripodyn) on the *generated* models
# (generated/*.hpp): forward and constrained dynamics, passive simulation,
# impacts and the outcomes of thesis Table 3.8. See docs/impacts.md.
set(TRIPODYN_RUNTIME_MODEL_LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_pendulum2
    tripodyn_model_tripod15 tripodyn_model_tripod12 tripodyn_model_semisimple Eigen3::Eigen)

tripodyn_add_test(test_runtime_models_dynamics
  SOURCES test_forward_dynamics_models.cpp test_constrained_dynamics_models.cpp test_emitted_factorization.cpp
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

# The smallest shapes of a model: no contacts, one coordinate, no runtime
# parameters, a floating base without contacts (models/ beside this file).
foreach(m arm2_free pendulum1_baked slider1_contact free_body)
  tripodyn_add_model(tripodyn_small_model_${m} MODEL ${CMAKE_CURRENT_SOURCE_DIR}/models/${m}.yaml
    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/small_models/${m})
endforeach()
tripodyn_add_test(test_runtime_small_models
  SOURCES test_small_models.cpp
  LIBS tripodyn_runtime tripodyn_small_model_arm2_free tripodyn_small_model_pendulum1_baked
       tripodyn_small_model_slider1_contact tripodyn_small_model_free_body Eigen3::Eigen)
target_compile_options(test_runtime_small_models PRIVATE -Wall -Wextra)
set_tests_properties(test_runtime_small_models PROPERTIES LABELS runtime_models TIMEOUT 120)

# The viewer page of tripodyn/viewer/ on leg3 and on a model without contacts.
tripodyn_add_test(test_runtime_viewer_page
  SOURCES test_viewer_page.cpp
  LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_small_model_arm2_free nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_options(test_runtime_viewer_page PRIVATE -Wall -Wextra)
set_tests_properties(test_runtime_viewer_page PROPERTIES LABELS runtime_models TIMEOUT 60)
