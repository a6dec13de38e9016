# Tests of the command-line program: test_cli.cpp runs the real `tripodyn`
# binary and checks its output against independent closed forms;
# test_cli_units.cpp tests the model-independent pieces (parsing, the
# generated-header comment, baked parameters) on a hand-written model.
if(TARGET tripodyn)
  # One executable, one ctest test per part (tripodyn_add_test_suite). The gait's and walk's parts need
  # the gait's runs in the program (TRIPODYN_CLI_GAIT_RUNS).
  set(gait_parts "")
  if(TRIPODYN_CLI_GAIT_RUNS)
    # the gait command: its JSON, the prototype's files, bad options (two gait searches: about 10 s);
    # tripodyn walk: its tables checked against the equations of motion computed here and against
    # tripodyn impact
    set(gait_parts PART tripodyn_cli_gait_tests TIMEOUT 600 SOURCES test_cli_gait.cpp
                   PART tripodyn_cli_walk_tests TIMEOUT 600 SOURCES test_cli_walk.cpp)
  endif()
  tripodyn_add_test_suite(tripodyn_cli_test_suite CLI
    LIBS nlohmann_json::nlohmann_json tripodyn_cli_core tripodyn_runtime tripodyn_model_tripod15
    # 20 s under ASan at -O0; CI runs that build beside the Release tests
    PART tripodyn_cli_tests TIMEOUT 240 SOURCES test_cli.cpp
    # hostile input to the analysis commands (gnuplot strings, bounds, NaN, exit codes)
    PART tripodyn_cli_hostile_tests TIMEOUT 300 SOURCES test_cli_hostile.cpp
    ${gait_parts}
    # the viewer: bad input, and the page in headless Chromium (its own test below)
    PART tripodyn_viewer_tests TIMEOUT 60 SOURCES test_viewer.cpp
    PART tripodyn_cli_unit_tests SOURCES test_cli_units.cpp)
  target_compile_options(tripodyn_cli_test_suite PRIVATE -Wall -Wextra)
  find_program(TRIPODYN_CHROMIUM NAMES chromium chromium-browser)
  target_compile_definitions(tripodyn_cli_test_suite PRIVATE TRIPODYN_CLI_GAIT_RUNS=$<BOOL:${TRIPODYN_CLI_GAIT_RUNS}>
    TRIPODYN_CHROMIUM="$<$<BOOL:${TRIPODYN_CHROMIUM}>:${TRIPODYN_CHROMIUM}>")
  # the page in headless Chromium ([browser], hidden): skipped (exit 77) without chromium
  add_test(NAME tripodyn_viewer_browser_test COMMAND tripodyn_cli_test_suite "[browser]" --use-colour no)
  set_tests_properties(tripodyn_viewer_browser_test PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
