# cmake -DTRIPODYN_SOURCE_DIR=<src> -DWORK_DIR=<dir> -P check_model_name_clash.cmake
# Configures tests/cmake/model_name_clash in each case and checks that two
# models of one name are refused with a message naming the clash, and that
# two such models in separate programs are accepted.
function(configure_case case expect_ok expect_text)
  set(bin "${WORK_DIR}/${case}")
  file(REMOVE_RECURSE "${bin}")
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -S "${TRIPODYN_SOURCE_DIR}/tests/cmake/model_name_clash" -B "${bin}"
            -DCASE=${case} -DTRIPODYN_SOURCE_DIR=${TRIPODYN_SOURCE_DIR}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \n]+" " " all "${out} ${err}")  # CMake wraps long messages
  if(expect_ok AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${case}: configure failed:\n${err}")
  endif()
  if(NOT expect_ok AND rc EQUAL 0)
    message(FATAL_ERROR "${case}: two models named arm were accepted")
  endif()
  if(expect_text AND NOT all MATCHES "${expect_text}")
    message(FATAL_ERROR "${case}: the message does not say '${expect_text}':\n${err}")
  endif()
endfunction()

configure_case(same_dir FALSE "a model named 'arm' \\(from .*b.yaml\\) is already generated into .*gen by target first")
configure_case(two_dirs FALSE "The INTERFACE_TRIPODYN_MODEL_arm property of \"second\" does not agree with the value of TRIPODYN_MODEL_arm already determined for \"program\"")
configure_case(two_dirs_two_programs TRUE "")
