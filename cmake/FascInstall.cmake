# `cmake --install`: the runtime and compiler libraries with their public headers (fas/), fasc
# and the stdlib, a CMake package (fasConfig.cmake, with a version file) and a pkg-config file.
include(CMakePackageConfigHelpers)

set(FAS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fas)
set(FAS_INSTALL_STDLIB ${CMAKE_INSTALL_DATADIR}/fasc/stdlib)

install(TARGETS fas_runtime fas_compiler fasc EXPORT fasTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/fas ${PROJECT_SOURCE_DIR}/compiler/include/fas
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib/ DESTINATION ${FAS_INSTALL_STDLIB} FILES_MATCHING PATTERN "*.fas")
install(EXPORT fasTargets NAMESPACE fas:: DESTINATION ${FAS_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fasConfig.cmake.in ${PROJECT_BINARY_DIR}/fasConfig.cmake
                              INSTALL_DESTINATION ${FAS_INSTALL_CMAKEDIR} PATH_VARS FAS_INSTALL_STDLIB)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fasConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fasConfig.cmake ${PROJECT_BINARY_DIR}/fasConfigVersion.cmake
        DESTINATION ${FAS_INSTALL_CMAKEDIR})

configure_file(${CMAKE_CURRENT_LIST_DIR}/fas.pc.in ${PROJECT_BINARY_DIR}/fas.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fas.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
