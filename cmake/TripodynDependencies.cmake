# Every dependency comes from a Debian 12 package (see README "Dependencies").
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8 cln)   # generator only
find_package(Eigen3 3.4 REQUIRED NO_MODULE)                         # runtime linear algebra
find_package(fmt REQUIRED)                                          # formatting in generator/CLI
find_package(yaml-cpp REQUIRED)                                     # model files
find_package(urdfdom REQUIRED)                                      # the tests: KDL trees from urdfdom's reading of URDF files
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)         # tripodyn-gen --from-urdf reads URDF with it
find_package(CLI11 REQUIRED)                                        # command lines
find_package(nlohmann_json 3 REQUIRED)                              # JSON output
find_package(Boost 1.74 REQUIRED)                                   # header-only Boost.Odeint
if(TRIPODYN_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()
if(TRIPODYN_BUILD_TESTS OR TRIPODYN_BUILD_BENCH)
  find_package(orocos_kdl REQUIRED)                                 # independent numeric peer
  add_library(tripodyn_kdl INTERFACE)
  target_include_directories(tripodyn_kdl INTERFACE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(tripodyn_kdl INTERFACE ${orocos_kdl_LIBRARIES})
endif()
if(TRIPODYN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
