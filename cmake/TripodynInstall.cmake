# `cmake --install build --prefix P`: the programs, the runtime headers, the
# bundled model files and a CMake package (config + version file, imported
# targets tripodyn::runtime and tripodyn::tripodyn-gen, tripodyn_add_model()).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TRIPODYN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/tripodyn)
set(TRIPODYN_INSTALL_MODELDIR ${CMAKE_INSTALL_DATADIR}/tripodyn/models)

install(TARGETS tripodyn-gen tripodyn_runtime EXPORT tripodynTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET tripodyn)
  install(TARGETS tripodyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/tripodyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${TRIPODYN_INSTALL_MODELDIR})
install(EXPORT tripodynTargets NAMESPACE tripodyn:: DESTINATION ${TRIPODYN_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tripodynConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tripodynConfig.cmake
  INSTALL_DESTINATION ${TRIPODYN_INSTALL_CMAKEDIR}
  PATH_VARS TRIPODYN_INSTALL_MODELDIR)
# 0.x: a new minor version may break the generated API
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tripodynConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/tripodynConfig.cmake
  ${PROJECT_BINARY_DIR}/tripodynConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/TripodynModel.cmake
  ${CMAKE_CURRENT_LIST_DIR}/TripodynPython.cmake
  DESTINATION ${TRIPODYN_INSTALL_CMAKEDIR})
