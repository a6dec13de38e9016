# Tests of the generated models: closed forms, physics identities, peers.
set(TRIPODYN_MODEL_LIBS tripodyn_model_leg3 tripodyn_model_pendulum2 tripodyn_model_tripod15
    tripodyn_model_tripod12 tripodyn_model_semisimple tripodyn_runtime)
# One executable, one ctest test per part (tripodyn_add_test_suite); the emitted functions as templates
# over the number type (<model>_templated.hpp, tripodyn-gen --templated) for the complex-step derivatives.
tripodyn_add_test_suite(test_models
  LIBS ${TRIPODYN_MODEL_LIBS} tripodyn_kdl_peer tripodyn_gen_lib Boost::headers
       tripodyn_model_leg3_templated tripodyn_model_pendulum2_templated tripodyn_model_semisimple_templated
       tripodyn_model_tripod15_templated tripodyn_model_tripod12_templated
  PART test_models SOURCES test_model_physics.cpp test_closed_forms.cpp test_semisimple_pendulum.cpp
  PART test_frame_transforms SOURCES test_frame_transforms.cpp
  PART test_models_vs_kdl SOURCES test_kdl_peer.cpp
  PART test_models_vs_ginac SOURCES test_ginac_evaluation.cpp
  PART test_thesis_errata SOURCES test_thesis_errata.cpp
  PART test_dynamics_derivatives SOURCES test_dynamics_derivatives.cpp)

# The dispatched build of the emitted functions (AVX2 clones where the CPU has
# AVX2) against the same generated sources built without clones.
set(baseline_models "")
foreach(model leg3 tripod15 tripod12)
  add_library(tripodyn_baseline_${model} OBJECT baseline_model.cpp)
  target_compile_definitions(tripodyn_baseline_${model} PRIVATE TRIPODYN_BASELINE_MODEL=${model})
  target_include_directories(tripodyn_baseline_${model} PRIVATE ${PROJECT_SOURCE_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(tripodyn_baseline_${model} tripodyn_model_${model})  # generated/ is regenerated first
  list(APPEND baseline_models $<TARGET_OBJECTS:tripodyn_baseline_${model}>)
endforeach()
tripodyn_add_test(test_target_clones
  SOURCES test_target_clones.cpp ${baseline_models}
  LIBS ${TRIPODYN_MODEL_LIBS})

# Functions written in parts (tripodyn-gen --split-above) against the bundled
# build of the same model: every function of more than 40 statements split.
set(split_dir ${CMAKE_CURRENT_BINARY_DIR}/split)
set(split_models "")
foreach(model leg3 tripod12)
  add_custom_command(
    OUTPUT ${split_dir}/${model}/${model}.cpp ${split_dir}/${model}/${model}.hpp
    COMMAND tripodyn-gen --quiet --split-above 40 ${PROJECT_SOURCE_DIR}/models/${model}.yaml -o ${split_dir}/${model}
    DEPENDS tripodyn-gen ${PROJECT_SOURCE_DIR}/models/${model}.yaml
    COMMENT "tripodyn-gen: ${model} with its functions in parts"
    VERBATIM)
  add_library(tripodyn_split_${model} OBJECT split_model.cpp ${split_dir}/${model}/${model}.cpp)
  set_source_files_properties(${split_dir}/${model}/${model}.cpp PROPERTIES HEADER_FILE_ONLY ON)
  target_compile_definitions(tripodyn_split_${model} PRIVATE TRIPODYN_SPLIT_MODEL=${model})
  target_include_directories(tripodyn_split_${model} PRIVATE ${split_dir}/${model} ${CMAKE_CURRENT_SOURCE_DIR})
  list(APPEND split_models $<TARGET_OBJECTS:tripodyn_split_${model}>)
endforeach()
tripodyn_add_test(test_split_functions
  SOURCES test_split_functions.cpp ${split_models}
  LIBS ${TRIPODYN_MODEL_LIBS})
target_compile_definitions(test_split_functions PRIVATE TRIPODYN_SPLIT_DIR="${split_dir}")
