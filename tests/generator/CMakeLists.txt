# Tests of the generator's front end and command line:
#   tripodyn_model_parser_tests  the parser against the corpus of broken model
#                                files in bad_models/ (each with the exact
#                                diagnostics in <name>.expected), through the
#                                library and through the tripodyn-gen binary;
#                                positive tests on models/*.yaml
#   tripodyn_hostile_input_tests extremes, name rules, all-or-nothing output of
#                                tripodyn-gen
#   tripodyn_limits_tests        each limit of the format: at it accepted, one beyond refused
#   tripodyn_determinism_tests   byte-identical output across processes, and
#                                tripodyn-gen --check on the committed generated/
# Both run the binary, so they depend on it and get its path at compile time.
#   tripodyn_sincos_tests        the vectorised sincos kernel vs std::sin, std::cos
#   tripodyn_factorization_support_tests  the factorisation's pivot test, as vectors and lane by lane
# A test that runs the tripodyn-gen binary: its path at compile time, built first.
# Two suites (tripodyn_add_test_suite: one executable each, a ctest test per part). The model parser and
# hostile input to the generator are also built and run under the sanitizers (scripts/sanitize.sh).
tripodyn_add_test_suite(tripodyn_generator_input_tests
  LIBS tripodyn_gen_lib
  PART tripodyn_model_parser_tests SOURCES test_model_parser.cpp
  PART tripodyn_hostile_input_tests SOURCES test_hostile_input.cpp)

# A variant of leg3 with only inverse_dynamics and gravity (functions:), for the function selection.
file(READ ${PROJECT_SOURCE_DIR}/models/leg3.yaml leg3_text)
string(REPLACE "\nmodel: leg3\n" "\nmodel: leg3_tau_g\n" leg3_tau_g_text "${leg3_text}")
string(APPEND leg3_tau_g_text "\nfunctions: [inverse_dynamics, gravity]\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/leg3_tau_g.yaml CONTENT "${leg3_tau_g_text}" @ONLY)
tripodyn_add_model(tripodyn_model_leg3_tau_g MODEL ${CMAKE_CURRENT_BINARY_DIR}/leg3_tau_g.yaml)

tripodyn_add_test_suite(tripodyn_generator_tests
  LIBS tripodyn_gen_lib tripodyn_model_leg3 tripodyn_model_leg3_tau_g Eigen3::Eigen
  PART tripodyn_limits_tests SOURCES test_limits.cpp
  PART tripodyn_determinism_tests SOURCES test_determinism.cpp
  # these two set the emitted headers' switches before including them: each its own compile
  PART tripodyn_sincos_tests SOURCES test_sincos_kernel.cpp
  PART tripodyn_factorization_support_tests SOURCES test_factorization_support.cpp
  PART tripodyn_readable_diff_tests SOURCES test_readable_diffs.cpp
  PART tripodyn_docs_excerpt_tests SOURCES test_docs_excerpts.cpp
  PART tripodyn_parameter_override_tests SOURCES test_parameter_overrides.cpp
  PART tripodyn_function_selection_tests SOURCES test_function_selection.cpp
  PART tripodyn_register_schedule_tests SOURCES test_register_schedule.cpp
  PART tripodyn_leg_lanes_tests SOURCES test_leg_lanes.cpp)
set_source_files_properties(test_sincos_kernel.cpp test_factorization_support.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUDE ON)
target_include_directories(tripodyn_generator_tests PRIVATE ${PROJECT_SOURCE_DIR}/generator/data)
foreach(suite tripodyn_generator_input_tests tripodyn_generator_tests)
  # the tests run tripodyn-gen itself
  target_compile_definitions(${suite} PRIVATE TRIPODYN_GEN_EXE="$<TARGET_FILE:tripodyn-gen>")
  add_dependencies(${suite} tripodyn-gen)
  target_compile_options(${suite} PRIVATE -Wall -Wextra)
endforeach()

foreach(model ${TRIPODYN_BUILT_MODELS})
  add_test(NAME tripodyn_generated_warnings_${model}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -Wall -Wextra -Werror ${PROJECT_SOURCE_DIR}/generated/${model}.cpp)
endforeach()
