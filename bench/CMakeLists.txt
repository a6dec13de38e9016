# Benchmarks (Google Benchmark): emitted code vs Orocos KDL vs GiNaC
# substitution, in one run. Not tests: docs/performance.md says how to run them.
add_executable(tripodyn_bench bench_main.cpp bench_report.cpp bench_models.cpp bench_ginac.cpp bench_controller.cpp
  bench_sincos.cpp)
target_link_libraries(tripodyn_bench PRIVATE benchmark::benchmark tripodyn_runtime tripodyn_kdl_peer tripodyn_gen_lib
  tripodyn_model_leg3 tripodyn_model_tripod15 tripodyn_model_tripod12 fmt::fmt example_controllers)
target_compile_definitions(tripodyn_bench PRIVATE TRIPODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(instruction_counts instruction_counts.cpp)
target_link_libraries(instruction_counts PRIVATE tripodyn_runtime tripodyn_model_leg3 tripodyn_model_tripod15
  tripodyn_model_tripod12)

# The phase-portrait engine: the 200 x 200 vector field of semisimple.
add_executable(tripodyn_bench_analysis bench_phase_portrait.cpp)
target_link_libraries(tripodyn_bench_analysis PRIVATE benchmark::benchmark tripodyn_runtime tripodyn_model_semisimple)
# bench_sincos.cpp includes the sincos kernel as the models do (generated/tripodyn_sincos.hpp).

# Several states in the lanes of one call against one a call (bench_lanes.cpp):
# the evidence for emitting a tripod's legs as lanes (docs/legs-as-lanes.md).
# tripod15 with legs B and C taken out, generated into the build tree only
tripodyn_add_model(tripodyn_bench_model_monopod9 MODEL ${CMAKE_CURRENT_SOURCE_DIR}/monopod9.yaml NAME monopod9)
# tripod15 with its legs leg by leg in plain double (tripodyn-gen --no-lanes), to time beside the lanes
file(READ ${PROJECT_SOURCE_DIR}/models/tripod15.yaml tripod15_text)
string(REPLACE "\nmodel: tripod15\n" "\nmodel: tripod15_plain\n" tripod15_plain_text "${tripod15_text}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/tripod15_plain.yaml CONTENT "${tripod15_plain_text}" @ONLY)
tripodyn_add_model(tripodyn_bench_model_tripod15_plain MODEL ${CMAKE_CURRENT_BINARY_DIR}/tripod15_plain.yaml NO_LANES)
# (leg3's and tripod12's functions as templates, <model>_templated.hpp; not tripod15's:
# its dynamics are emitted with its legs in lanes already)
add_executable(tripodyn_bench_lanes bench_lanes.cpp)
# as_number<a vector of 4 doubles> is always inlined into the AVX2 functions: no call passes the vector
target_compile_options(tripodyn_bench_lanes PRIVATE -Wno-psabi)
target_link_libraries(tripodyn_bench_lanes PRIVATE benchmark::benchmark_main tripodyn_model_leg3_templated
  tripodyn_model_tripod12_templated tripodyn_model_leg3 tripodyn_model_tripod15
  tripodyn_model_tripod12 tripodyn_bench_model_monopod9 tripodyn_bench_model_tripod15_plain tripodyn_runtime)

# A quadruped with 45 links on fixed joints against the same tree without
# them (bench/fixed_links/), imported from URDF at build time: the importer
# merges fixed links into their parents, so the two should time alike.
set(fixed_link_models "")
foreach(robot quadruped_plain quadruped_fixed_links)
  set(yaml ${CMAKE_CURRENT_BINARY_DIR}/fixed_links/${robot}.yaml)
  add_custom_command(
    OUTPUT ${yaml}
    COMMAND tripodyn::tripodyn-gen --from-urdf ${CMAKE_CURRENT_SOURCE_DIR}/fixed_links/${robot}.urdf --floating-base
            --functions inverse_dynamics,mass_matrix -o ${yaml}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixed_links/${robot}.urdf tripodyn-gen
    COMMENT "tripodyn-gen: importing bench/fixed_links/${robot}.urdf"
    VERBATIM)
  tripodyn_add_model(tripodyn_bench_model_${robot} MODEL ${yaml} NAME ${robot}
    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixed_links/${robot})
  list(APPEND fixed_link_models tripodyn_bench_model_${robot})
endforeach()
add_executable(tripodyn_bench_fixed_links bench_fixed_links.cpp)
target_link_libraries(tripodyn_bench_fixed_links PRIVATE benchmark::benchmark_main ${fixed_link_models})

# Code placement (bench_code_placement.cpp): the same calls in builds whose
# code lies 0, 16, 32, 48, 1 552 and 3 104 bytes further on.
foreach(pad 0 16 32 48 1552 3104)
  add_executable(tripodyn_bench_placement_${pad} bench_code_placement.cpp)
  target_compile_definitions(tripodyn_bench_placement_${pad} PRIVATE TRIPODYN_PLACEMENT_PAD=${pad})
  target_link_libraries(tripodyn_bench_placement_${pad} PRIVATE benchmark::benchmark_main tripodyn_runtime
    tripodyn_model_leg3 tripodyn_model_tripod15 tripodyn_model_tripod12)
endforeach()

# The hybrid simulator: one drop-and-land of tripod15 (bench_hybrid.cpp).
add_executable(tripodyn_bench_hybrid bench_hybrid.cpp)
target_link_libraries(tripodyn_bench_hybrid PRIVATE benchmark::benchmark tripodyn_runtime tripodyn_model_tripod15)

# The kick-and-swing gait: one step, the search for the gait, one step with its feasibility (bench_gait.cpp).
add_executable(tripodyn_bench_gait bench_gait.cpp)
target_link_libraries(tripodyn_bench_gait PRIVATE benchmark::benchmark tripodyn_runtime tripodyn_model_tripod15_gait)

# tripodyn walk's loop: one kick-and-swing step of tripod15 and 1 000 steps (bench_walk.cpp).
add_executable(tripodyn_bench_walk bench_walk.cpp)
target_link_libraries(tripodyn_bench_walk PRIVATE benchmark::benchmark tripodyn_runtime tripodyn_model_tripod15_gait)
