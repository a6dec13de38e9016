# tripodyn_add_model(<target> MODEL <file.yaml> [NAME <model>] [OUTPUT_DIR <dir>]
#                    [SET <param>=<value>...] [NO_LANES])
#
# Generates the dynamics of a model file with tripodyn-gen (the imported
# target tripodyn::tripodyn-gen of find_package(tripodyn), or the one this
# build makes) and compiles them into the static library <target>, whose
# include directory holds <model>.hpp. The code is regenerated whenever the
# model file or the generator changes, and only that model's code.
#
#   NAME        the model's name (its `model:` key), which names the generated
#               files. Left out, it is asked from an installed generator
#               (tripodyn-gen --print-name, at configure time), or, in the
#               build that makes the generator, taken to be the file's stem.
#               Either way the generator checks it (--expect-name).
#   OUTPUT_DIR  where <model>.hpp/.cpp go; default ${CMAKE_CURRENT_BINARY_DIR}/generated.
#               tripodyn's own build passes its committed generated/ folder so
#               that a change of physics shows up in `git diff`.
#   SET         parameter values used instead of the file's (tripodyn-gen --set);
#               the generated header records them.
#   NO_LANES    repeated legs emitted leg by leg in plain double, not in the
#               lanes of one vector (tripodyn-gen --no-lanes; docs/legs-as-lanes.md).
function(tripodyn_add_model target)
  cmake_parse_arguments(ARG "NO_LANES" "MODEL;NAME;OUTPUT_DIR" "SET" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tripodyn_add_model(${target}): unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_MODEL)
    message(FATAL_ERROR "tripodyn_add_model(${target}): MODEL <file.yaml> is required")
  endif()
  get_filename_component(model_file "${ARG_MODEL}" ABSOLUTE)
  if(NOT EXISTS "${model_file}" AND NOT ARG_NAME)  # with NAME it may be made by a custom command
    message(FATAL_ERROR "tripodyn_add_model(${target}): no such model file: ${model_file}")
  endif()
  if(NOT TARGET tripodyn::tripodyn-gen)
    message(FATAL_ERROR "tripodyn_add_model(${target}): no tripodyn::tripodyn-gen target; "
                        "call find_package(tripodyn CONFIG REQUIRED) first")
  endif()

  set(set_args "")
  foreach(assignment IN LISTS ARG_SET)
    if(NOT assignment MATCHES "^[A-Za-z_][A-Za-z0-9_]*=.")
      message(FATAL_ERROR "tripodyn_add_model(${target}): SET '${assignment}' is not <param>=<value>")
    endif()
    list(APPEND set_args --set "${assignment}")
  endforeach()
  if(ARG_NO_LANES)
    list(APPEND set_args --no-lanes)
  endif()

  # The generator: a file on disk (installed), or a target of this build.
  get_target_property(generator_imported tripodyn::tripodyn-gen IMPORTED)
  if(generator_imported)
    get_target_property(generator_file tripodyn::tripodyn-gen LOCATION)
    set(generator_dep "${generator_file}")
  else()
    get_target_property(generator_dep tripodyn::tripodyn-gen ALIASED_TARGET)
    if(NOT generator_dep)
      set(generator_dep tripodyn::tripodyn-gen)
    endif()
  endif()

  set(model_name "${ARG_NAME}")
  if(NOT model_name AND generator_imported)
    execute_process(
      COMMAND "${generator_file}" --print-name ${set_args} "${model_file}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE model_name ERROR_VARIABLE why
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "tripodyn_add_model(${target}): ${why}")
    endif()
    # a new name in the file means new file names: configure again then
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${model_file}")
  elseif(NOT model_name)
    get_filename_component(model_name "${model_file}" NAME_WE)
  endif()

  set(out_dir "${ARG_OUTPUT_DIR}")
  if(NOT out_dir)
    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  endif()
  add_custom_command(
    OUTPUT "${out_dir}/${model_name}.hpp" "${out_dir}/${model_name}.cpp"
    COMMAND "$<TARGET_FILE:tripodyn::tripodyn-gen>" --quiet --expect-name "${model_name}" ${set_args}
            "${model_file}" -o "${out_dir}"
    DEPENDS "${model_file}" ${generator_dep}
    COMMENT "tripodyn-gen: deriving ${model_name} from ${ARG_MODEL}"
    VERBATIM)
  add_library(${target} STATIC "${out_dir}/${model_name}.cpp" "${out_dir}/${model_name}.hpp")
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out_dir}>")
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
