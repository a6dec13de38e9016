# Tests of the command-line program: test_cli.cpp runs the real `tripodyn`
# binary and checks its output against independent closed forms;
# test_cli_units.cpp tests the model-independent pieces (parsing, the
# generated-header comment, baked parameters) on a hand-written model.
if(TARGET tripodyn)
  # 20 s under ASan at -O0; CI runs that build beside the Release tests
  tripodyn_add_cli_test(tripodyn_cli_tests
    SOURCES test_cli.cpp
    LIBS nlohmann_json::nlohmann_json
    TIMEOUT 240)
  target_compile_definitions(tripodyn_cli_tests PRIVATE TRIPODYN_CLI_GAIT_RUNS=$<BOOL:${TRIPODYN_CLI_GAIT_RUNS}>)

  # hostile input to the analysis commands (gnuplot strings, bounds, NaN, exit codes)
  tripodyn_add_cli_test(tripodyn_cli_hostile_tests
    SOURCES test_cli_hostile.cpp
    LIBS nlohmann_json::nlohmann_json
    TIMEOUT 300)

  # the gait command: its JSON, the prototype's files, bad options (two gait searches: about 10 s);
  # walk's below: both need the gait's runs in the program (TRIPODYN_CLI_GAIT_RUNS)
  if(TRIPODYN_CLI_GAIT_RUNS)
    tripodyn_add_cli_test(tripodyn_cli_gait_tests
      SOURCES test_cli_gait.cpp
      LIBS nlohmann_json::nlohmann_json
      TIMEOUT 600)
  endif()

  # the viewer: bad input, and the page in headless Chromium (skipped, exit 77, without chromium)
  find_program(TRIPODYN_CHROMIUM NAMES chromium chromium-browser)
  tripodyn_add_test(tripodyn_viewer_tests
    SOURCES test_viewer.cpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(tripodyn_viewer_tests PRIVATE TRIPODYN_EXE="$<TARGET_FILE:tripodyn>"
    TRIPODYN_CHROMIUM="$<$<BOOL:${TRIPODYN_CHROMIUM}>:${TRIPODYN_CHROMIUM}>")
  add_dependencies(tripodyn_viewer_tests tripodyn)
  set_tests_properties(tripodyn_viewer_tests PROPERTIES TIMEOUT 60)
  add_test(NAME tripodyn_viewer_browser_test COMMAND tripodyn_viewer_tests "[browser]" --use-colour no)
  set_tests_properties(tripodyn_viewer_browser_test PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

  if(TRIPODYN_CLI_GAIT_RUNS)
    # tripodyn walk: its tables checked against the equations of motion computed here and against tripodyn impact
    tripodyn_add_cli_test(tripodyn_cli_walk_tests
      SOURCES test_cli_walk.cpp
      LIBS nlohmann_json::nlohmann_json tripodyn_runtime tripodyn_model_tripod15
      TIMEOUT 600)
  endif()

  tripodyn_add_test(tripodyn_cli_unit_tests
    SOURCES test_cli_units.cpp
    LIBS tripodyn_cli_core)
  target_compile_options(tripodyn_cli_unit_tests PRIVATE -Wall -Wextra)
endif()
