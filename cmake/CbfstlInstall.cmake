# install/export so that a consumer writes find_package(cbfstl) and links cbfstl::cbfstl.
include(CMakePackageConfigHelpers)

get_property(_targets GLOBAL PROPERTY CBFSTL_MODULE_TARGETS)
install(TARGETS cbfstl ${_targets} EXPORT cbfstlTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/cbfstl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cbfstl)
install(EXPORT cbfstlTargets NAMESPACE cbfstl:: DESTINATION ${_cmake_dir})
configure_package_config_file(cmake/cbfstlConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cbfstlConfig.cmake
                              INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cbfstlConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cbfstlConfig.cmake
              ${PROJECT_BINARY_DIR}/cbfstlConfigVersion.cmake
        DESTINATION ${_cmake_dir})
