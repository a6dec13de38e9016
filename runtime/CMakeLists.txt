# Header-only runtime: algorithms on any generated model (runtime/include/tripodyn).
add_library(tripodyn_runtime INTERFACE)
add_library(tripodyn::runtime ALIAS tripodyn_runtime)
set_target_properties(tripodyn_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(tripodyn_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(tripodyn_runtime INTERFACE cxx_std_20)
target_link_libraries(tripodyn_runtime INTERFACE Eigen3::Eigen Boost::headers)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
