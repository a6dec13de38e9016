# tripodyn_number_type_variant(<out_var> MODEL <model> DIR <dir> PREFIX <prefix>
#                              FUNCTIONS <f>... [NAMESPACE <ns>] [LANE_STORES])
#
# Build-tree only (tests and benchmarks; not installed): the header
# <dir>/<prefix>_<model>.hpp holding the named functions of the committed
# generated/<model>.cpp as templates over the number type (see
# number_type_variant.cmake), remade when the generated code changes.
# Appends the header to <out_var> (a list, for a target's sources).
set(TRIPODYN_NUMBER_TYPE_VARIANT_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/number_type_variant.cmake")
function(tripodyn_number_type_variant out_var)
  cmake_parse_arguments(ARG "LANE_STORES" "MODEL;DIR;PREFIX;NAMESPACE" "FUNCTIONS" ${ARGN})
  if(NOT ARG_NAMESPACE)
    set(ARG_NAMESPACE complex_step)
  endif()
  set(header "${ARG_DIR}/${ARG_PREFIX}_${ARG_MODEL}.hpp")
  string(REPLACE ";" "," functions "${ARG_FUNCTIONS}")
  set(lane_stores OFF)
  if(ARG_LANE_STORES)
    set(lane_stores ON)
  endif()
  add_custom_command(
    OUTPUT "${header}"
    COMMAND ${CMAKE_COMMAND} -DMODEL=${ARG_MODEL} -DSOURCE=${PROJECT_SOURCE_DIR}/generated/${ARG_MODEL}.cpp
            -DOUTPUT=${header} -DFUNCTIONS=${functions} -DNAMESPACE=${ARG_NAMESPACE} -DLANE_STORES=${lane_stores}
            -P "${TRIPODYN_NUMBER_TYPE_VARIANT_SCRIPT}"
    DEPENDS "${PROJECT_SOURCE_DIR}/generated/${ARG_MODEL}.cpp" "${TRIPODYN_NUMBER_TYPE_VARIANT_SCRIPT}"
            tripodyn_model_${ARG_MODEL}
    COMMENT "${ARG_NAMESPACE} variant of ${ARG_MODEL}"
    VERBATIM)
  set(${out_var} ${${out_var}} "${header}" PARENT_SCOPE)
endfunction()
