cmake_minimum_required(VERSION 3.25)
project(tripodyn VERSION 0.1.0 LANGUAGES CXX)

# Data flow of the project, one folder a stage:
#   models/*.yaml --(generator/: tripodyn-gen, GiNaC)--> generated/*.{hpp,cpp}
#   generated/ + runtime/ (Eigen, odeint) --> tripodyn CLI, tests, benchmarks
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRIPODYN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TRIPODYN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TRIPODYN_BUILD_PYTHON "Build the Python module tripodyn (pybind11, numpy; python/)" ON)
# OFF: `tripodyn gait` and `walk` check their options, then exit 2 without running the gait (`reproduce`'s gait
# figures fail), whose libraries the CLI then neither links nor builds (the sanitized build: none of its tests runs them)
option(TRIPODYN_CLI_GAIT_RUNS "Build the CLI's gait search and walk (runtime/cli/gait_search.cpp, walk_run.cpp)" ON)
option(TRIPODYN_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies TRIPODYN_SANITIZE)" OFF)
option(TRIPODYN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" ${TRIPODYN_FUZZ})

if(TRIPODYN_SANITIZE)
  # Every UB report is an error. EIGEN_MALLOC_ALREADY_ALIGNED: the system
  # KDL library frees Eigen matrices with plain free(); without it ASan sees
  # Eigen's aligned free of a plain malloc as a heap-buffer-overflow.
  # scripts/lsan.supp holds the one known leak (libcln's, at exit).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# g++ collects its garbage only past 1 GiB: the runtime's and Eigen's
# templates make a file allocate several GiB, and the collections cost 3-5 %
# of its CPU compiled alone (docs/build-time.md). Same object files; about 250 MB more a job.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(--param=ggc-min-expand=100 --param=ggc-min-heapsize=1048576)
endif()

# generator/ and tests/ use precompiled headers: ccache caches a file that
# includes one only with these settings (otherwise it compiles it every time)
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache$")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TripodynDependencies)
include(TripodynModel)

add_subdirectory(generator)
add_subdirectory(generated)
add_subdirectory(runtime)
if(TRIPODYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# the bundled model files, for examples/ (the installed package sets the same variable)
set(TRIPODYN_MODEL_DIR ${PROJECT_SOURCE_DIR}/models)
add_subdirectory(examples)
if(TRIPODYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRIPODYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TRIPODYN_FUZZ)
  add_subdirectory(fuzz)
endif()
include(TripodynInstall)
