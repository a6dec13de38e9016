# The generator: model file -> kinematic tree -> symbolic dynamics (GiNaC)
# -> expression graph (CSE) -> emitted C++. Only this folder uses GiNaC.

# The sincos kernel is a real header (the tests include it) and a string of
# the generator (which writes it once per output folder, tripodyn_sincos.hpp).
set(TRIPODYN_SINCOS_KERNEL ${CMAKE_CURRENT_SOURCE_DIR}/data/tripodyn_sincos.inc)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TRIPODYN_SINCOS_KERNEL})
file(READ ${TRIPODYN_SINCOS_KERNEL} TRIPODYN_SINCOS_KERNEL_TEXT)
configure_file(src/sincos_kernel.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/sincos_kernel.cpp @ONLY)
add_library(tripodyn_gen_lib STATIC
  src/model_parser.cpp
  src/model_names.cpp
  src/yaml_limits.cpp
  src/yaml_positions.cpp
  src/expression_reader.cpp
  src/section_readers.cpp
  src/model_checks.cpp
  src/symbolic_tree.cpp
  src/leg_lanes.cpp
  src/program.cpp
  src/forward_motion.cpp
  src/inverse_dynamics.cpp
  src/mass_matrix.cpp
  src/coriolis_matrix.cpp
  src/dynamics_derivatives.cpp
  src/energy.cpp
  src/contact_terms.cpp
  src/derive.cpp
  src/expression_graph.cpp
  src/graph_writer.cpp
  src/lane_plan.cpp
  src/register_schedule.cpp
  src/emit_cpp.cpp
  src/emit_header.cpp
  src/emit_source.cpp
  src/emit_templated.cpp
  src/sincos_kernel_header.cpp
  src/text_files.cpp
  src/output_checks.cpp
  src/urdf_import.cpp
  src/urdf_inertia.cpp
  src/urdf_read.cpp
  src/urdf_xml_scan.cpp
  src/urdf_export.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/sincos_kernel.cpp)
target_include_directories(tripodyn_gen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tripodyn_gen_lib PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt PRIVATE PkgConfig::TINYXML)
target_compile_options(tripodyn_gen_lib PRIVATE -Wall -Wextra)

add_executable(tripodyn-gen tools/tripodyn_gen.cpp tools/urdf_commands.cpp)
target_link_libraries(tripodyn-gen PRIVATE tripodyn_gen_lib CLI11::CLI11)
# the same name as the installed package's imported target: tripodyn_add_model() uses it
add_executable(tripodyn::tripodyn-gen ALIAS tripodyn-gen)
