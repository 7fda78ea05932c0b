# find_package(cbfstl [COMPONENTS ...]) inside this build (examples/, a project written for an
# installed cbfstl) finds the targets defined here: CMake looks in
# CMAKE_FIND_PACKAGE_REDIRECTS_DIR before any installed package.
include(CMakePackageConfigHelpers)
file(WRITE ${CMAKE_FIND_PACKAGE_REDIRECTS_DIR}/cbfstl-config.cmake [=[
# cbfstl from the build tree that includes this project; a component is a module built there.
foreach(_cbfstl_component IN LISTS cbfstl_FIND_COMPONENTS)
  if(TARGET cbfstl::${_cbfstl_component})
    set(cbfstl_${_cbfstl_component}_FOUND TRUE)
  else()
    set(cbfstl_${_cbfstl_component}_FOUND FALSE)
    if(cbfstl_FIND_REQUIRED_${_cbfstl_component})
      set(cbfstl_FOUND FALSE)
      set(cbfstl_NOT_FOUND_MESSAGE "module ${_cbfstl_component} is not part of this build")
    endif()
  endif()
endforeach()
]=])
write_basic_package_version_file(${CMAKE_FIND_PACKAGE_REDIRECTS_DIR}/cbfstl-config-version.cmake
                                  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
