# tripodyn_add_model(<target> MODEL <file.yaml> [OUTPUT_DIR <dir>] [GENERATOR <tripodyn-gen>])
#
# Generates the dynamics of a model file with tripodyn-gen and compiles them
# into the static library <target>, whose include directory holds
# <model>.hpp. The code is regenerated whenever the model file or the
# generator changes. OUTPUT_DIR defaults to ${CMAKE_CURRENT_BINARY_DIR}/generated;
# this repository passes its committed generated/ folder so that a change
# of physics shows up in `git diff`. GENERATOR defaults to the tripodyn-gen
# target of this build (or the TRIPODYN_GENERATOR variable).
function(tripodyn_add_model target)
  cmake_parse_arguments(ARG "" "MODEL;OUTPUT_DIR;GENERATOR" "" ${ARGN})
  if(NOT ARG_MODEL)
    message(FATAL_ERROR "tripodyn_add_model(${target}): MODEL <file.yaml> is required")
  endif()
  get_filename_component(model_file "${ARG_MODEL}" ABSOLUTE)
  if(NOT EXISTS "${model_file}")
    message(FATAL_ERROR "tripodyn_add_model(${target}): no such model file: ${model_file}")
  endif()
  # The generated files are named after the model's `model:` key.
  file(STRINGS "${model_file}" name_line REGEX "^model:[ \t]*[A-Za-z_][A-Za-z0-9_]*")
  if(NOT name_line)
    message(FATAL_ERROR "${model_file}: no top-level 'model: <name>' line")
  endif()
  list(GET name_line 0 name_line)
  string(REGEX REPLACE "^model:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*" "\\1" model_name "${name_line}")
  set(out_dir "${ARG_OUTPUT_DIR}")
  if(NOT out_dir)
    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  endif()
  set(generator "${ARG_GENERATOR}")
  if(NOT generator)
    if(TARGET tripodyn-gen)
      set(generator tripodyn-gen)
    elseif(TRIPODYN_GENERATOR)
      set(generator "${TRIPODYN_GENERATOR}")
    else()
      message(FATAL_ERROR "tripodyn_add_model(${target}): no tripodyn-gen (pass GENERATOR or set TRIPODYN_GENERATOR)")
    endif()
  endif()
  set(generator_dep "")
  if(TARGET ${generator})
    set(generator_dep ${generator})
    set(generator "$<TARGET_FILE:${generator}>")
  endif()
  add_custom_command(
    OUTPUT "${out_dir}/${model_name}.hpp" "${out_dir}/${model_name}.cpp"
    COMMAND "${generator}" "${model_file}" -o "${out_dir}"
    DEPENDS "${model_file}" ${generator_dep}
    COMMENT "tripodyn-gen: deriving ${model_name} from ${ARG_MODEL}"
    VERBATIM)
  add_library(${target} STATIC "${out_dir}/${model_name}.cpp" "${out_dir}/${model_name}.hpp")
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out_dir}>")
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
