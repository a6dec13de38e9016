# Tests of the header-only runtime (runtime/include/tripodyn) against the
# hand-written models in tests/support (closed-form pendulum2, point mass,
# telescopic tripod).
set(TRIPODYN_RUNTIME_TEST_SOURCES
  test_support_models.cpp
  test_data.cpp
  test_contacts.cpp
  test_sparse_ltdl.cpp
  test_pivoted_ldlt.cpp
  test_forward_dynamics.cpp
  test_constrained_dynamics.cpp
  test_impact.cpp
  test_table_3_8.cpp
  test_simulate.cpp
  test_outcome.cpp
)
tripodyn_add_test(tripodyn_runtime_tests
  SOURCES ${TRIPODYN_RUNTIME_TEST_SOURCES}
  LIBS tripodyn_runtime)
target_compile_options(tripodyn_runtime_tests PRIVATE -Wall -Wextra)
# Each file instantiates the runtime on the same hand-written models: compiled
# as one unity unit, each instantiation is compiled once (names at file scope
# must then differ between the files).
set_target_properties(tripodyn_runtime_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# The runtime's other tests, one executable (tripodyn_add_test_suite), which replaces the global
# operator new to count allocations (test_no_allocation.cpp; the other files do not mind).
tripodyn_add_test_suite(tripodyn_runtime_suite
  LIBS tripodyn_runtime tripodyn_model_leg3 tripodyn_model_pendulum2 tripodyn_model_tripod15
       tripodyn_model_tripod12 tripodyn_model_semisimple
  PART tripodyn_runtime_noalloc_tests SOURCES test_no_allocation.cpp
  # the algorithm entry points (tripodyn.hpp) on the generated models
  PART tripodyn_runtime_algorithm_tests SOURCES test_algorithms.cpp
  # the atomic output file of the CLI and the viewer (tripodyn/atomic_file.hpp)
  PART tripodyn_atomic_file_tests SOURCES test_atomic_file.cpp)
target_compile_options(tripodyn_runtime_suite PRIVATE -Wall -Wextra)
target_include_directories(tripodyn_runtime_suite PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime_models)
