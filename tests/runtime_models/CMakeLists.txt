# Tests of the runtime (runtime/include/tripodyn) on the *generated* models
# (generated/*.hpp): forward and constrained dynamics, passive simulation,
# impacts and the outcomes of thesis Table 3.8. See docs/impacts.md.
set(TRIPODYN_RUNTIME_MODEL_LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_pendulum2
    tripodyn_model_tripod15 tripodyn_model_tripod12 tripodyn_model_semisimple Eigen3::Eigen)

# The smallest shapes of a model: no contacts, one coordinate, no runtime
# parameters, a floating base without contacts (models/ beside this file).
foreach(m arm2_free pendulum1_baked slider1_contact free_body)
  tripodyn_add_model(tripodyn_small_model_${m} MODEL ${CMAKE_CURRENT_SOURCE_DIR}/models/${m}.yaml
    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/small_models/${m})
endforeach()
# One executable, one ctest test per part (tripodyn_add_test_suite).
tripodyn_add_test_suite(test_runtime_models
  LIBS ${TRIPODYN_RUNTIME_MODEL_LIBS} tripodyn_small_model_arm2_free tripodyn_small_model_pendulum1_baked
       tripodyn_small_model_slider1_contact tripodyn_small_model_free_body nlohmann_json::nlohmann_json
  PART test_runtime_models_dynamics LABELS runtime_models
    SOURCES test_forward_dynamics_models.cpp test_constrained_dynamics_models.cpp test_emitted_factorization.cpp
  PART test_runtime_models_simulate LABELS runtime_models SOURCES test_simulate_models.cpp
  PART test_runtime_models_impact LABELS runtime_models SOURCES test_impact_models.cpp test_table_3_8_models.cpp
  # the smallest shapes of a model: no contacts, one coordinate, no runtime parameters, a floating base
  # without contacts (models/ beside this file)
  PART test_runtime_small_models LABELS runtime_models SOURCES test_small_models.cpp
  # the viewer page of tripodyn/viewer/ on leg3 and on a model without contacts
  PART test_runtime_viewer_page LABELS runtime_models TIMEOUT 60 SOURCES test_viewer_page.cpp)
target_compile_options(test_runtime_models PRIVATE -Wall -Wextra)
