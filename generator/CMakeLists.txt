# The generator: model file -> kinematic tree -> symbolic dynamics (GiNaC)
# -> expression graph (CSE) -> emitted C++. Only this folder uses GiNaC.
# src/ has one folder per stage: parse/ (model file -> ModelSpec), derive/
# (kinematic tree and the symbolic algorithms), optimise/ (expression graph,
# lanes, statement order), emit/ (the C++ files), urdf/ (URDF <-> model file).

# The headers the generator writes once per output folder (tripodyn_sincos.hpp,
# tripodyn_factorization_support.hpp) are real files here (the tests include
# them) and strings of the generator.
set(TRIPODYN_SINCOS_KERNEL ${CMAKE_CURRENT_SOURCE_DIR}/data/tripodyn_sincos.inc)
set(TRIPODYN_FACTORIZATION_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/data/tripodyn_factorization_support.inc)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TRIPODYN_SINCOS_KERNEL} ${TRIPODYN_FACTORIZATION_SUPPORT})
file(READ ${TRIPODYN_SINCOS_KERNEL} TRIPODYN_SINCOS_KERNEL_TEXT)
file(READ ${TRIPODYN_FACTORIZATION_SUPPORT} TRIPODYN_FACTORIZATION_SUPPORT_TEXT)
configure_file(src/emit/support_texts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/support_texts.cpp @ONLY)
add_library(tripodyn_gen_lib STATIC
  src/parse/model_parser.cpp
  src/parse/model_names.cpp
  src/parse/yaml_limits.cpp
  src/parse/yaml_positions.cpp
  src/parse/expression_reader.cpp
  src/parse/section_readers.cpp
  src/parse/model_checks.cpp
  src/parse/legs_section.cpp
  src/derive/symbolic_tree.cpp
  src/derive/leg_lanes.cpp
  src/derive/program.cpp
  src/derive/forward_motion.cpp
  src/derive/inverse_dynamics.cpp
  src/derive/mass_matrix.cpp
  src/derive/coriolis_matrix.cpp
  src/derive/dynamics_derivatives.cpp
  src/derive/energy.cpp
  src/derive/contact_terms.cpp
  src/derive/frame_poses.cpp
  src/derive/derive.cpp
  src/optimise/expression_graph.cpp
  src/optimise/lane_plan.cpp
  src/optimise/register_schedule.cpp
  src/emit/graph_writer.cpp
  src/emit/emit_cpp.cpp
  src/emit/emit_header.cpp
  src/emit/emit_source.cpp
  src/emit/split_function.cpp
  src/emit/emit_templated.cpp
  src/emit/ltdl_code.cpp
  src/emit/support_headers.cpp
  src/emit/text_files.cpp
  src/emit/output_checks.cpp
  src/emit/frame_poses.cpp
  src/urdf/urdf_import.cpp
  src/urdf/urdf_inertia.cpp
  src/urdf/urdf_read.cpp
  src/urdf/urdf_xml_scan.cpp
  src/urdf/urdf_export.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/support_texts.cpp)
target_include_directories(tripodyn_gen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tripodyn_gen_lib PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt PRIVATE PkgConfig::TINYXML)
target_compile_options(tripodyn_gen_lib PRIVATE -Wall -Wextra)
# Each stage's files compiled as one unity unit (parse, derive, optimise, emit, urdf): the headers and
# the templates they share are compiled once a stage, not once a file. Names in the anonymous
# namespaces of a stage's files must therefore differ.
set_target_properties(tripodyn_gen_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
get_target_property(gen_sources tripodyn_gen_lib SOURCES)
foreach(source ${gen_sources})
  if(source MATCHES "^src/([a-z]+)/")
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP ${CMAKE_MATCH_1})
  endif()
endforeach()
# GiNaC, yaml-cpp and fmt parsed once for the library's files, not in each
target_precompile_headers(tripodyn_gen_lib PRIVATE
  <ginac/ginac.h> <yaml-cpp/yaml.h> <fmt/format.h> <algorithm> <map> <optional> <set> <sstream> <string> <vector>)

add_executable(tripodyn-gen tools/tripodyn_gen.cpp tools/urdf_commands.cpp)
target_link_libraries(tripodyn-gen PRIVATE tripodyn_gen_lib CLI11::CLI11)
# the same name as the installed package's imported target: tripodyn_add_model() uses it
add_executable(tripodyn::tripodyn-gen ALIAS tripodyn-gen)
