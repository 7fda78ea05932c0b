# Helpers shared by every cbfstl target.

# Warnings private to cbfstl's own targets.
add_library(cbfstl_warnings INTERFACE)
target_compile_options(cbfstl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
if(CBFSTL_WERROR)
  target_compile_options(cbfstl_warnings INTERFACE -Werror)
endif()

# cbfstl_add_module(NAME SOURCES src... [DEPS target...] [PRIVATE_DEPS target...]
#                   [PACKAGES package...] [PKG_CONFIG module...])
# Defines the static library cbfstl_NAME, aliased cbfstl::NAME, exported as cbfstl::NAME.
# PACKAGES (find_package names) and PKG_CONFIG modules are what the module needs outside
# cbfstl: found here, and recorded so that the installed package config finds them again for
# a consumer of this module (CbfstlInstall.cmake), and for no other module's consumer.
# PKG_CONFIG module `m` becomes the imported target PkgConfig::M (upper case).
function(cbfstl_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS;PACKAGES;PKG_CONFIG" ${ARGN})
  foreach(package IN LISTS ARG_PACKAGES)
    find_package(${package} REQUIRED)
  endforeach()
  if(ARG_PKG_CONFIG)
    find_package(PkgConfig REQUIRED)
    foreach(module IN LISTS ARG_PKG_CONFIG)
      string(TOUPPER ${module} prefix)
      pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${module})
    endforeach()
  endif()
  set(target cbfstl_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(cbfstl::${name} ALIAS ${target})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                                          $<BUILD_INTERFACE:cbfstl_warnings>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  set_property(GLOBAL APPEND PROPERTY CBFSTL_MODULE_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY CBFSTL_MODULES_BUILT ${name})
  set(uses "")
  foreach(dep IN LISTS ARG_DEPS)
    if(dep MATCHES "^cbfstl::(.+)$")
      list(APPEND uses ${CMAKE_MATCH_1})
    endif()
  endforeach()
  set_property(GLOBAL PROPERTY CBFSTL_MODULE_USES_${name} ${uses})
  set_property(GLOBAL PROPERTY CBFSTL_MODULE_PACKAGES_${name} ${ARG_PACKAGES})
  set_property(GLOBAL PROPERTY CBFSTL_MODULE_PKG_CONFIG_${name} ${ARG_PKG_CONFIG})
endfunction()

# cbfstl_add_module_set(NAME PARTS part...)
# A module built as several libraries, cbfstl_NAME_part each (cbfstl_add_module, defined
# before this): defines the interface library cbfstl_NAME, aliased and exported as
# cbfstl::NAME, that links them all, so that a consumer of the whole module (and the
# package component NAME, whose headers are include/cbfstl/NAME/) names one target.
function(cbfstl_add_module_set name)
  cmake_parse_arguments(ARG "" "" "PARTS" ${ARGN})
  set(target cbfstl_${name})
  add_library(${target} INTERFACE)
  add_library(cbfstl::${name} ALIAS ${target})
  set(uses "")
  foreach(part IN LISTS ARG_PARTS)
    target_link_libraries(${target} INTERFACE cbfstl::${name}_${part})
    list(APPEND uses ${name}_${part})
  endforeach()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY CBFSTL_MODULE_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY CBFSTL_MODULES_BUILT ${name})
  set_property(GLOBAL PROPERTY CBFSTL_MODULE_USES_${name} ${uses})
  set_property(GLOBAL PROPERTY CBFSTL_MODULE_PACKAGES_${name} "")
  set_property(GLOBAL PROPERTY CBFSTL_MODULE_PKG_CONFIG_${name} "")
endfunction()
