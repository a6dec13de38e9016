# tripodyn_add_model(<target> MODEL <file.yaml> [NAME <model>] [OUTPUT_DIR <dir>]
#                    [SET <param>=<value>...] [NO_LANES] [TEMPLATED <dir>] [RUNTIME] [GAIT] [PYTHON])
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
#               that a change of physics shows up in `git diff`. The folder also
#               gets the two headers its models' sources include, tripodyn_sincos.hpp
#               (the sincos kernel) and tripodyn_factorization_support.hpp (the
#               factorisation's pivot test and lane helpers): one rule per folder
#               writes them, however many models share them.
#   SET         parameter values used instead of the file's (tripodyn-gen --set);
#               the generated header records them.
#   NO_LANES    repeated legs emitted leg by leg in plain double, not in the
#               lanes of one vector (tripodyn-gen --no-lanes; docs/legs-as-lanes.md).
#   TEMPLATED   also <dir>/<model>_templated.hpp (tripodyn-gen --templated): every
#               function as a template over its number type, for complex-step
#               derivatives and several states a call in tests and benchmarks;
#               the target <target>_templated brings it (and links <target>).
#   RUNTIME     also the library <target>_runtime: the runtime's templates (the hybrid simulator, ...)
#               compiled once for this model. Its header <model>_runtime.hpp includes <model>.hpp and
#               the runtime's headers and declares the instances (tripodyn/runtime_instantiation.hpp),
#               so that a file using them does not compile them again; link <target>_runtime, include it.
#   GAIT        also the library <target>_gait: the kick-and-swing gait (tripodyn/gait/) compiled
#               once for this model, a tripod (analysis::TripodModel). Its header
#               <model>_gait.hpp includes <model>.hpp and the gait's headers and declares
#               the instances (tripodyn/gait/gait_instantiation.hpp), so that a file using
#               the gait does not compile it again; link <target>_gait, include it
#               (with RUNTIME it includes <model>_runtime.hpp and links <target>_runtime).
#   PYTHON      also the Python module tripodyn_model_<model> (target <target>_python,
#               in ${CMAKE_CURRENT_BINARY_DIR}/python; TripodynPython.cmake): with that
#               folder on PYTHONPATH, tripodyn.models.<model>() is the model.
#
# Two models of one name are refused: in one OUTPUT_DIR when the second is
# added, in different ones when a program links both (CMake's generate step
# names the property TRIPODYN_MODEL_<name> and the targets).
include("${CMAKE_CURRENT_LIST_DIR}/TripodynPython.cmake")

function(tripodyn_add_model target)
  cmake_parse_arguments(ARG "NO_LANES;RUNTIME;GAIT;PYTHON" "MODEL;NAME;OUTPUT_DIR;TEMPLATED" "SET" ${ARGN})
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
  # The folder's headers: the first model generated there makes their rule
  # (a target, so that models of other CMake directories can wait for it).
  get_filename_component(out_dir "${out_dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  string(MD5 out_dir_key "${out_dir}")
  set(kernel_target tripodyn_sincos_kernel_${out_dir_key})
  if(NOT TARGET ${kernel_target})
    add_custom_command(
      OUTPUT "${out_dir}/tripodyn_sincos.hpp" "${out_dir}/tripodyn_factorization_support.hpp"
      COMMAND "$<TARGET_FILE:tripodyn::tripodyn-gen>" --quiet --kernel-only -o "${out_dir}"
      DEPENDS ${generator_dep}
      COMMENT "tripodyn-gen: the sincos kernel and factorisation support of ${out_dir}"
      VERBATIM)
    add_custom_target(${kernel_target} DEPENDS "${out_dir}/tripodyn_sincos.hpp" "${out_dir}/tripodyn_factorization_support.hpp")
  endif()
  set(templated_outputs "")
  set(templated_args "")
  if(ARG_TEMPLATED)
    get_filename_component(templated_dir "${ARG_TEMPLATED}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    set(templated_outputs "${templated_dir}/${model_name}_templated.hpp")
    set(templated_args --templated "${templated_dir}")
  endif()
  # Two models of one name: the same files in one OUTPUT_DIR (refused here), or one C++ class
  # tripodyn::models::<name> in two libraries, of which a program linking both would silently get one
  # (refused when such a program is generated: the compatible interface property below differs).
  get_filename_component(out_key "${out_dir}/${model_name}" ABSOLUTE)
  get_property(earlier GLOBAL PROPERTY "TRIPODYN_MODEL_FILES_${out_key}")
  if(earlier)
    message(FATAL_ERROR "tripodyn_add_model(${target}): a model named '${model_name}' (from ${ARG_MODEL}) is "
                        "already generated into ${out_dir} by ${earlier}: two models of one name would write the same "
                        "${model_name}.hpp/.cpp and define the same class tripodyn::models::${model_name}; give one "
                        "of them another `model:` name")
  endif()
  set_property(GLOBAL PROPERTY "TRIPODYN_MODEL_FILES_${out_key}" "target ${target} (from ${ARG_MODEL})")
  add_custom_command(
    OUTPUT "${out_dir}/${model_name}.hpp" "${out_dir}/${model_name}.cpp" ${templated_outputs}
    COMMAND "$<TARGET_FILE:tripodyn::tripodyn-gen>" --quiet --no-kernel --expect-name "${model_name}" ${set_args}
            "${model_file}" -o "${out_dir}" ${templated_args}
    DEPENDS "${model_file}" ${generator_dep}
    COMMENT "tripodyn-gen: deriving ${model_name} from ${ARG_MODEL}"
    VERBATIM)
  add_library(${target} STATIC "${out_dir}/${model_name}.cpp" "${out_dir}/${model_name}.hpp" ${templated_outputs})
  add_dependencies(${target} ${kernel_target})
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out_dir}>")
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(ARG_TEMPLATED)
    add_library(${target}_templated INTERFACE)
    target_include_directories(${target}_templated INTERFACE "$<BUILD_INTERFACE:${templated_dir}>")
    target_link_libraries(${target}_templated INTERFACE ${target})
  endif()
  # a program linking two libraries of model <name> stops CMake with "The INTERFACE_TRIPODYN_MODEL_<name>
  # property of <target> does not agree with the value of TRIPODYN_MODEL_<name> already determined"
  set_property(TARGET ${target} PROPERTY "INTERFACE_TRIPODYN_MODEL_${model_name}"
               "${target}: two libraries of model ${model_name} in one program; give one another model name")
  set_property(TARGET ${target} APPEND PROPERTY COMPATIBLE_INTERFACE_STRING "TRIPODYN_MODEL_${model_name}")
  set(gait_model_target ${target})
  set(gait_model_header "${model_name}.hpp")
  if(ARG_RUNTIME)
    tripodyn_add_runtime_library(${target}_runtime MODEL_TARGET ${target} NAME ${model_name})
    set(gait_model_target ${target}_runtime)
    set(gait_model_header "${model_name}_runtime.hpp")
  endif()
  if(ARG_GAIT)
    tripodyn_add_gait_library(${target}_gait MODEL_TARGET ${gait_model_target} NAME ${model_name}
                              MODEL_HEADER ${gait_model_header})
  endif()
  if(ARG_PYTHON)
    tripodyn_add_python_module(${target}_python MODEL_TARGET ${target} NAME ${model_name})
  endif()
endfunction()

# The runtime's instances for model <model> (tripodyn_add_model's RUNTIME): <target>, a static library of
# one source, and its header <model>_runtime.hpp, both written into ${CMAKE_CURRENT_BINARY_DIR}/<target>.
function(tripodyn_add_runtime_library target)
  cmake_parse_arguments(ARG "" "MODEL_TARGET;NAME" "" ${ARGN})
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  set(model_type "::tripodyn::models::${ARG_NAME}")
  file(CONFIGURE OUTPUT "${dir}/${ARG_NAME}_runtime.hpp" CONTENT
"#pragma once
// Written by tripodyn_add_model(RUNTIME): the runtime's templates for model ${ARG_NAME}, whose
// instances the library ${target} holds (tripodyn/runtime_instantiation.hpp).
#include \"${ARG_NAME}.hpp\"
#include \"tripodyn/runtime_instantiation.hpp\"

TRIPODYN_RUNTIME_EXTERN(${model_type})
")
  file(CONFIGURE OUTPUT "${dir}/${ARG_NAME}_runtime.cpp" CONTENT
"// Written by tripodyn_add_model(RUNTIME): the runtime's instances for model ${ARG_NAME}.
#include \"${ARG_NAME}_runtime.hpp\"

TRIPODYN_RUNTIME_INSTANTIATE(${model_type})
")
  tripodyn_add_instance_library(${target} "${dir}" ${ARG_NAME}_runtime ${ARG_MODEL_TARGET})
endfunction()

# The gait's instances for model <model> (tripodyn_add_model's GAIT): <target>, a static library of one
# source, and its header <model>_gait.hpp, both written into ${CMAKE_CURRENT_BINARY_DIR}/<target>.
function(tripodyn_add_gait_library target)
  cmake_parse_arguments(ARG "" "MODEL_TARGET;NAME;MODEL_HEADER" "" ${ARGN})
  if(NOT ARG_MODEL_HEADER)
    set(ARG_MODEL_HEADER "${ARG_NAME}.hpp")
  endif()
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  set(model_type "::tripodyn::models::${ARG_NAME}")
  file(CONFIGURE OUTPUT "${dir}/${ARG_NAME}_gait.hpp" CONTENT
"#pragma once
// Written by tripodyn_add_model(GAIT): the kick-and-swing gait of model ${ARG_NAME}, whose
// instances the library ${target} holds (tripodyn/gait/gait_instantiation.hpp).
#include \"${ARG_MODEL_HEADER}\"
#include \"tripodyn/gait/gait_instantiation.hpp\"

TRIPODYN_GAIT_EXTERN(${model_type})
")
  file(CONFIGURE OUTPUT "${dir}/${ARG_NAME}_gait.cpp" CONTENT
"// Written by tripodyn_add_model(GAIT): the gait's instances for model ${ARG_NAME}. Not through
// ${ARG_NAME}_gait.hpp: the runtime's instances are declared there, and the gait's step inlines them.
#include \"${ARG_NAME}.hpp\"
#include \"tripodyn/gait/gait_instantiation.hpp\"

TRIPODYN_GAIT_INSTANTIATE(${model_type})
")
  tripodyn_add_instance_library(${target} "${dir}" ${ARG_NAME}_gait ${ARG_MODEL_TARGET})
endfunction()

# The static library <target> of the written <dir>/<stem>.cpp and its header <stem>.hpp, on the model's
# library <model_target> and the runtime (the tree's target, or the installed package's).
function(tripodyn_add_instance_library target dir stem model_target)
  add_library(${target} STATIC "${dir}/${stem}.cpp" "${dir}/${stem}.hpp")
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${dir}>")
  if(TARGET tripodyn::runtime)
    target_link_libraries(${target} PUBLIC ${model_target} tripodyn::runtime)
  else()
    target_link_libraries(${target} PUBLIC ${model_target} tripodyn_runtime)
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
