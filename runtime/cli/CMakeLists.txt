# The command-line program `tripodyn`: list, eval, simulate, impact, torques,
# push, phase-portrait, reproduce, view, gait and walk on
# the bundled generated models (TRIPODYN_BUILT_MODELS, set by generated/).

# cli_models.hpp: the #include of every bundled model and the X-macro
# TRIPODYN_CLI_MODELS(X) listing them, written at configure time.
set(cli_models_hpp ${CMAKE_CURRENT_BINARY_DIR}/include/cli_models.hpp)
set(model_targets "")
set(model_includes "")
set(model_list "")
foreach(model ${TRIPODYN_BUILT_MODELS})
  if(TARGET tripodyn_model_${model})
    list(APPEND model_targets tripodyn_model_${model})
    string(APPEND model_includes "#include \"${model}.hpp\"\n")
    string(APPEND model_list " X(${model})")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${cli_models_hpp} CONTENT
"#pragma once
// Written by runtime/cli/CMakeLists.txt: the models compiled into tripodyn.
${model_includes}
#define TRIPODYN_CLI_MODELS(X)${model_list}
")

# Model-independent pieces (parsing, atomic files, the
# Model interface's helpers and the ModelAdapter template): also used by
# the unit tests in tests/cli.
add_library(tripodyn_cli_core STATIC
  cli_common.cpp
  model_helpers.cpp
  output_set.cpp
  plot_output.cpp
  walk_csv.cpp
  viewer/motion_csv.cpp
  viewer/viewer_page.cpp)
target_include_directories(tripodyn_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The viewer's page (tripodyn/viewer/, header-only, shared with the Python
# modules): three.js is read when a page is made, from Debian's libjs-three
# (or the environment's TRIPODYN_THREE_JS_DIR), and inlined in the page. PUBLIC:
# every translation unit that includes the header must see the same folder.
set(TRIPODYN_THREE_JS_DIR /usr/share/javascript/three CACHE PATH "Folder of three.min.js (Debian libjs-three)")
target_compile_definitions(tripodyn_cli_core PUBLIC TRIPODYN_THREE_JS_DIR="${TRIPODYN_THREE_JS_DIR}")
target_link_libraries(tripodyn_cli_core PUBLIC
  tripodyn_runtime fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_options(tripodyn_cli_core PRIVATE -Wall -Wextra)
# one unity unit, as the commands below: fmt, nlohmann-json and Eigen compiled once for its files
set_target_properties(tripodyn_cli_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# The figures of `tripodyn reproduce`: one file a figure under figures/,
# each registering itself (figures/figure_registry.hpp). Listed by a glob so
# that a new figure is a new file; compiled into the executable (not a
# static library) so that no registrar is dropped by the linker.
file(GLOB figure_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/figures/fig_*.cpp)
list(SORT figure_sources)

# The command line and its commands, an object library so that the options
# fuzz target (fuzz/fuzz_cli_options.cpp) links the very same objects as
# the program; the program is main.cpp and these.
# The gait's runs (the search of `gait` and `reproduce gait`, the walk of
# `walk`) are two files of their own on the gait's libraries; without them
# (TRIPODYN_CLI_GAIT_RUNS=OFF) gait_runs_absent.cpp stands in for both.
if(TRIPODYN_CLI_GAIT_RUNS)
  set(gait_run_sources gait_search.cpp walk_run.cpp)
else()
  set(gait_run_sources gait_runs_absent.cpp)
endif()
add_library(tripodyn_cli_commands OBJECT
  command_line.cpp
  model_registry.cpp
  command_list.cpp
  command_eval.cpp
  command_simulate.cpp
  command_impact.cpp
  command_torques.cpp
  command_push.cpp
  command_phase_portrait.cpp
  command_reproduce.cpp
  command_view.cpp
  command_gait.cpp
  gait_report.cpp
  gait_files.cpp
  command_walk.cpp
  ${gait_run_sources}
  figures/figure_registry.cpp
  ${figure_sources})
# Every command file includes CLI11, nlohmann-json and Eigen, whose inline
# functions each translation unit compiles again (about 11 s of CPU a file at
# -O3): the commands are compiled as one unity unit instead, so that names in
# the anonymous namespaces of its files must differ (each figure file's
# helpers are in a namespace of its own). It also compiles once what several
# files instantiate: the model registry's adapters and the figures the same
# phase-portrait, balance and push analyses of semisimple and pendulum2,
# `torques` and the three-leg figure the same stance of tripod15_rt, the gait
# and walk commands the same gait headers (79.7 s of CPU, against 75.1 +
# 19.5 s as two units and 146.6 s as five: commands, registry, `torques`,
# figures, gait).
set_target_properties(tripodyn_cli_commands PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(tripodyn_cli_commands PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(tripodyn_cli_commands PUBLIC tripodyn_cli_core ${model_targets} tripodyn_model_tripod15_rt
  CLI11::CLI11)
set(gait_libraries tripodyn_model_tripod15_gait tripodyn_model_tripod15_rt_gait)
if(TRIPODYN_CLI_GAIT_RUNS)
  target_link_libraries(tripodyn_cli_commands PUBLIC ${gait_libraries})
else()  # their headers only (the options' types), the libraries neither linked nor built for the CLI
  foreach(library ${gait_libraries} tripodyn_model_tripod15_runtime)
    target_include_directories(tripodyn_cli_commands
      PRIVATE $<TARGET_PROPERTY:${library},INTERFACE_INCLUDE_DIRECTORIES>)
  endforeach()
endif()
target_compile_options(tripodyn_cli_commands PRIVATE -Wall -Wextra)

add_executable(tripodyn main.cpp)
target_link_libraries(tripodyn PRIVATE tripodyn_cli_commands)
target_compile_options(tripodyn PRIVATE -Wall -Wextra)
