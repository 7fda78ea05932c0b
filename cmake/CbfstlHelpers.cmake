# Helpers shared by every cbfstl target.

# Warnings private to cbfstl's own targets.
add_library(cbfstl_warnings INTERFACE)
target_compile_options(cbfstl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
if(CBFSTL_WERROR)
  target_compile_options(cbfstl_warnings INTERFACE -Werror)
endif()

# cbfstl_add_module(NAME SOURCES src... [DEPS target...] [PRIVATE_DEPS target...])
# Defines the static library cbfstl_NAME, aliased cbfstl::NAME, exported as cbfstl::NAME.
function(cbfstl_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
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
endfunction()
