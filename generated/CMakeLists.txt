# The bundled models. Their generated code lives in this (committed) folder:
# the build regenerates it when a model file or the generator changes, and
# CI checks that it is up to date (tripodyn-gen --check).
set(TRIPODYN_MODELS leg3 pendulum2 tripod15 tripod12 semisimple)
set(TRIPODYN_BUILT_MODELS "")
# the tripods: their gait compiled once (target tripodyn_model_<model>_gait); tripod15 also its hybrid
# simulator (tripodyn_model_tripod15_runtime), for the hybrid tests
set(gait_tripod15 RUNTIME GAIT)
foreach(model ${TRIPODYN_MODELS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/models/${model}.yaml)
    tripodyn_add_model(tripodyn_model_${model}
      MODEL ${PROJECT_SOURCE_DIR}/models/${model}.yaml
      OUTPUT_DIR ${CMAKE_CURRENT_SOURCE_DIR} ${gait_${model}}
      TEMPLATED ${CMAKE_CURRENT_BINARY_DIR}/templated)  # for the tests and benchmarks, not committed
    list(APPEND TRIPODYN_BUILT_MODELS ${model})
  endif()
endforeach()
set(TRIPODYN_BUILT_MODELS ${TRIPODYN_BUILT_MODELS} PARENT_SCOPE)

# Variants of the bundled models for parameter studies (models/variants/):
# generated into the build tree, not committed, not in `tripodyn list`.
# tripod15_rt = tripod15 with runtime masses (tripodyn torques three-leg).
tripodyn_add_model(tripodyn_model_tripod15_rt MODEL ${PROJECT_SOURCE_DIR}/models/variants/tripod15_rt.yaml GAIT)
