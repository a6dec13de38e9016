# Independent numeric peer on Orocos KDL (tests and benchmarks compare the
# generated dynamics against it). Self-contained: the model facts are copied
# into kdl_peer.cpp from docs/model-definitions.md; nothing is read at build time.
add_library(tripodyn_kdl_peer STATIC kdl_peer.cpp)
target_include_directories(tripodyn_kdl_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tripodyn_kdl_peer PUBLIC tripodyn_kdl Eigen3::Eigen)
target_compile_features(tripodyn_kdl_peer PUBLIC cxx_std_20)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tripodyn_kdl_peer PRIVATE -Wall -Wextra)
endif()

tripodyn_add_test(test_kdl_peer_selfcheck
  SOURCES test_kdl_peer_selfcheck.cpp
  LIBS tripodyn_kdl_peer)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(test_kdl_peer_selfcheck PRIVATE -Wall -Wextra)
endif()
