# tripodyn_add_python_module(<target> MODEL_TARGET <library> NAME <model> [OUTPUT_DIR <dir>]
#                            [ANALYSES NONE | <analysis>...])
#
# The Python module of a generated model: tripodyn_model_<model>, built from
# one translation unit that binds the model (runtime/include/tripodyn/python/
# bind_model.hpp, templated on the model) and links <library> (a target of
# tripodyn_add_model(), which calls this for its PYTHON option). The module
# goes into OUTPUT_DIR (default ${CMAKE_CURRENT_BINARY_DIR}/python); with that
# folder and tripodyn's Python package on PYTHONPATH, tripodyn.models.<model>()
# is the model. ANALYSES: the analysis methods to bind, of phase_portrait, push,
# three_leg, gait (or NONE); left out, every one the model can use, found by the
# compiler (which then parses all of their headers, about 4 s of CPU).
#
# tripodyn_find_python(): the interpreter and pybind11 (Debian: python3-dev,
# python3-numpy, pybind11-dev). Without -DPython3_EXECUTABLE it takes the
# first python3 that imports numpy, from PATH and then /usr/bin: a python3
# of pyenv or a virtualenv first on PATH may lack numpy.
macro(tripodyn_find_python)
  if(NOT Python3_EXECUTABLE)
    find_program(tripodyn_path_python3 NAMES python3 NO_CACHE)
    foreach(candidate IN ITEMS ${tripodyn_path_python3} /usr/bin/python3)
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE tripodyn_numpy_rc OUTPUT_QUIET ERROR_QUIET)
      if(tripodyn_numpy_rc EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python interpreter of tripodyn's bindings (has numpy)")
        break()
      endif()
    endforeach()
    if(NOT Python3_EXECUTABLE)
      message(FATAL_ERROR "tripodyn Python bindings: no python3 with numpy (install python3-numpy, or give "
                          "-DPython3_EXECUTABLE=/path/to/python3)")
    endif()
  endif()
  if(NOT TARGET Python3::Module)
    find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  endif()
  if(NOT TARGET pybind11::headers)
    find_package(pybind11 2.6 CONFIG REQUIRED)
  endif()
  # the module file's suffix, e.g. .cpython-311-x86_64-linux-gnu.so
  if(NOT TRIPODYN_PYTHON_MODULE_SUFFIX)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))"
                    OUTPUT_VARIABLE suffix OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(TRIPODYN_PYTHON_MODULE_SUFFIX "${suffix}" CACHE INTERNAL "")
  endif()
endmacro()

function(tripodyn_add_python_module target)
  cmake_parse_arguments(ARG "" "MODEL_TARGET;NAME;OUTPUT_DIR" "ANALYSES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_MODEL_TARGET OR NOT ARG_NAME)
    message(FATAL_ERROR "tripodyn_add_python_module(${target} MODEL_TARGET <library> NAME <model> [OUTPUT_DIR <dir>])")
  endif()
  tripodyn_find_python()
  set(out_dir "${ARG_OUTPUT_DIR}")
  if(NOT out_dir)
    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/python")
  endif()
  set(module tripodyn_model_${ARG_NAME})
  set(source "${CMAKE_CURRENT_BINARY_DIR}/${target}/${module}.cpp")
  set(analysis_includes "#include \"tripodyn/python/bind_analysis.hpp\"\n")
  set(analysis_calls "  tripodyn::python::bind_analysis<M>(cls);\n")
  if(DEFINED ARG_ANALYSES)
    set(analysis_includes "")
    set(analysis_calls "")
    foreach(analysis IN LISTS ARG_ANALYSES)
      if(analysis STREQUAL "NONE")
        continue()
      elseif(NOT analysis MATCHES "^(phase_portrait|push|three_leg|gait)$")
        message(FATAL_ERROR "tripodyn_add_python_module(${target}): ANALYSES: no analysis '${analysis}' "
                            "(phase_portrait, push, three_leg, gait, NONE)")
      endif()
      string(APPEND analysis_includes "#include \"tripodyn/python/bind_${analysis}.hpp\"\n")
      string(APPEND analysis_calls "  tripodyn::python::bind_${analysis}<M>(cls);\n")
    endforeach()
  endif()
  # a model with the gait's library (tripodyn_add_model's GAIT): its instances, not compiled again here
  set(model_header "${ARG_NAME}.hpp")
  set(gait_target "")
  if(TARGET ${ARG_MODEL_TARGET}_gait)
    set(model_header "${ARG_NAME}_gait.hpp")
    set(gait_target ${ARG_MODEL_TARGET}_gait)
  endif()
  file(CONFIGURE OUTPUT "${source}" CONTENT
"// Written by tripodyn_add_python_module(): the Python module of model ${ARG_NAME}.
#include \"${model_header}\"
#include \"tripodyn/python/bind_model.hpp\"
${analysis_includes}
PYBIND11_MODULE(${module}, module) {
  using M = tripodyn::models::${ARG_NAME};
  auto cls = tripodyn::python::bind_model<M>(module);
${analysis_calls}}
")
  add_library(${target} MODULE "${source}")
  if(TARGET tripodyn::runtime)
    target_link_libraries(${target} PRIVATE tripodyn::runtime)
  else()
    target_link_libraries(${target} PRIVATE tripodyn_runtime)
  endif()
  target_link_libraries(${target} PRIVATE ${ARG_MODEL_TARGET} ${gait_target} pybind11::headers Python3::Module)
  # -O2: the bindings are glue around the model's own code (compiled as its library says)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O2>)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME ${module} SUFFIX "${TRIPODYN_PYTHON_MODULE_SUFFIX}"
    LIBRARY_OUTPUT_DIRECTORY "${out_dir}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()
