# The command-line program `tripodyn`: list, eval, simulate and impact on
# the bundled generated models (TRIPODYN_BUILT_MODELS, set by generated/).

# Build-time helper: embeds the comment block of every generated header
# (parameters runtime/baked, descriptions) into cli_models.hpp.
add_executable(tripodyn_cli_embed embed_model_headers.cpp)
target_compile_options(tripodyn_cli_embed PRIVATE -Wall -Wextra)

set(cli_models_hpp ${CMAKE_CURRENT_BINARY_DIR}/include/cli_models.hpp)
set(embed_args "")
set(embed_deps "")
set(model_targets "")
foreach(model ${TRIPODYN_BUILT_MODELS})
  if(TARGET tripodyn_model_${model})
    set(header ${PROJECT_SOURCE_DIR}/generated/${model}.hpp)
    list(APPEND embed_args "${model}=${header}")
    list(APPEND embed_deps ${header})
    list(APPEND model_targets tripodyn_model_${model})
  endif()
endforeach()
add_custom_command(
  OUTPUT ${cli_models_hpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/include
  COMMAND tripodyn_cli_embed ${cli_models_hpp} ${embed_args}
  DEPENDS tripodyn_cli_embed ${embed_deps}
  COMMENT "tripodyn CLI: embedding the generated model headers' comment blocks"
  VERBATIM)

# Model-independent pieces (parsing, atomic files, header comments, the
# Model interface's helpers and the ModelAdapter template): also used by
# the unit tests in tests/cli.
add_library(tripodyn_cli_core STATIC
  cli_common.cpp
  header_comment.cpp
  model_helpers.cpp)
target_include_directories(tripodyn_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tripodyn_cli_core PUBLIC
  tripodyn_runtime fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_options(tripodyn_cli_core PRIVATE -Wall -Wextra)

add_executable(tripodyn
  main.cpp
  model_registry.cpp
  command_list.cpp
  command_eval.cpp
  command_simulate.cpp
  command_impact.cpp
  ${cli_models_hpp})
target_include_directories(tripodyn PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(tripodyn PRIVATE tripodyn_cli_core ${model_targets} CLI11::CLI11)
target_compile_options(tripodyn PRIVATE -Wall -Wextra)
