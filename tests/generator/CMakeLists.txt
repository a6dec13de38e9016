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
function(runs_the_generator test)
  target_compile_definitions(${test} PRIVATE TRIPODYN_GEN_EXE="$<TARGET_FILE:tripodyn-gen>")
  add_dependencies(${test} tripodyn-gen)
  target_compile_options(${test} PRIVATE -Wall -Wextra)
endfunction()

tripodyn_add_test(tripodyn_model_parser_tests
  SOURCES test_model_parser.cpp
  LIBS tripodyn_gen_lib)
runs_the_generator(tripodyn_model_parser_tests)

tripodyn_add_test(tripodyn_hostile_input_tests
  SOURCES test_hostile_input.cpp
  LIBS tripodyn_gen_lib)
runs_the_generator(tripodyn_hostile_input_tests)

tripodyn_add_test(tripodyn_limits_tests
  SOURCES test_limits.cpp
  LIBS tripodyn_gen_lib)
runs_the_generator(tripodyn_limits_tests)

tripodyn_add_test(tripodyn_determinism_tests
  SOURCES test_determinism.cpp)
runs_the_generator(tripodyn_determinism_tests)

# The vectorised sincos kernel that every generated .cpp includes, tested as
# that very file (generated/tripodyn_sincos.hpp, from generator/data/tripodyn_sincos.inc);
# leg3's library brings generated/ as an include folder, and the kernel's rule before it.
tripodyn_add_test(tripodyn_sincos_tests
  SOURCES test_sincos_kernel.cpp
  LIBS tripodyn_model_leg3)
target_include_directories(tripodyn_sincos_tests PRIVATE ${PROJECT_SOURCE_DIR}/generator/data)
target_compile_options(tripodyn_sincos_tests PRIVATE -Wall -Wextra)

# The factorisation's helpers that every generated .cpp with a factorisation
# includes, likewise tested as that very file (generated/tripodyn_factorization_support.hpp,
# from generator/data/tripodyn_factorization_support.inc), and lane by lane.
tripodyn_add_test(tripodyn_factorization_support_tests
  SOURCES test_factorization_support.cpp
  LIBS tripodyn_model_leg3)
target_include_directories(tripodyn_factorization_support_tests PRIVATE ${PROJECT_SOURCE_DIR}/generator/data)
target_compile_options(tripodyn_factorization_support_tests PRIVATE -Wall -Wextra)

# Readable diffs: a changed baked value changes only the lines that state it.
tripodyn_add_test(tripodyn_readable_diff_tests
  SOURCES test_readable_diffs.cpp)
runs_the_generator(tripodyn_readable_diff_tests)

# docs/generated-code.md quotes the committed generated/ files verbatim.
tripodyn_add_test(tripodyn_docs_excerpt_tests
  SOURCES test_docs_excerpts.cpp)

# tripodyn-gen --set / --print-name: overrides equal editing the file; bad ones are errors
tripodyn_add_test(tripodyn_parameter_override_tests
  SOURCES test_parameter_overrides.cpp
  LIBS tripodyn_gen_lib)
runs_the_generator(tripodyn_parameter_override_tests)
# `functions:` (docs/model-format.md): leg3 asking for inverse dynamics and gravity only,
# made from models/leg3.yaml at configure time so that it cannot drift from it.
file(READ ${PROJECT_SOURCE_DIR}/models/leg3.yaml leg3_text)
string(REPLACE "\nmodel: leg3\n" "\nmodel: leg3_tau_g\n" leg3_tau_g_text "${leg3_text}")
string(APPEND leg3_tau_g_text "\nfunctions: [inverse_dynamics, gravity]\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/leg3_tau_g.yaml CONTENT "${leg3_tau_g_text}" @ONLY)
tripodyn_add_model(tripodyn_model_leg3_tau_g MODEL ${CMAKE_CURRENT_BINARY_DIR}/leg3_tau_g.yaml)
tripodyn_add_test(tripodyn_function_selection_tests
  SOURCES test_function_selection.cpp
  LIBS tripodyn_model_leg3_tau_g tripodyn_model_leg3 Eigen3::Eigen)

# The order the emitter writes its statements in (few live values, same operations),
# and the committed generated/ written in it (run from the repository root, as ctest does)
tripodyn_add_test(tripodyn_register_schedule_tests
  SOURCES test_register_schedule.cpp
  LIBS tripodyn_gen_lib)
target_compile_options(tripodyn_register_schedule_tests PRIVATE -Wall -Wextra)

# Repeated legs found in the tree, and tripod15's derivatives in lanes (leg_lanes.hpp)
tripodyn_add_test(tripodyn_leg_lanes_tests
  SOURCES test_leg_lanes.cpp
  LIBS tripodyn_gen_lib)

# The committed generated code compiles without a warning under -Wall -Wextra
# (no parameter named and unread: the emitter leaves such names out)
foreach(model ${TRIPODYN_BUILT_MODELS})
  add_test(NAME tripodyn_generated_warnings_${model}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -Wall -Wextra -Werror ${PROJECT_SOURCE_DIR}/generated/${model}.cpp)
endforeach()
