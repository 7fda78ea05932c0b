cmake_minimum_required(VERSION 3.25)
project(cbfstl VERSION 0.1.0 DESCRIPTION "STL + control barrier function social navigation"
        LANGUAGES CXX)

set(CBFSTL_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CBFSTL_TOP_LEVEL ON)
endif()

option(CBFSTL_BUILD_TESTS "Build the test suite" ${CBFSTL_TOP_LEVEL})
option(CBFSTL_BUILD_APPS "Build the cbfstl command-line tool" ${CBFSTL_TOP_LEVEL})
option(CBFSTL_BUILD_EXAMPLES "Build the examples" ${CBFSTL_TOP_LEVEL})
option(CBFSTL_BUILD_BENCH "Build the Google Benchmark suite" OFF)
option(CBFSTL_BUILD_PYTHON "Build the Python package (python/) where Python 3 and pybind11 are found"
       ${CBFSTL_TOP_LEVEL})
option(CBFSTL_WERROR "Treat warnings of cbfstl's own targets as errors" OFF)
set(CBFSTL_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address;undefined")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CbfstlHelpers)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(CBFSTL_SANITIZE)
  list(JOIN CBFSTL_SANITIZE "," _cbfstl_sanitizers)
  add_compile_options(-fsanitize=${_cbfstl_sanitizers} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_cbfstl_sanitizers})
endif()

# The library, one static library per module; dependencies point one way:
# model, qp, stl (leaves) <- cbf <- control <- sim <- io <- report, video <- apps.
# A plain variable, not a cache entry: a cached list would keep an existing build directory
# on the modules it was first configured with.
set(CBFSTL_MODULES model qp stl cbf control sim io report video)
foreach(module IN LISTS CBFSTL_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

# Umbrella target: cbfstl::cbfstl links every module that is built.
add_library(cbfstl INTERFACE)
add_library(cbfstl::cbfstl ALIAS cbfstl)
get_property(_cbfstl_built GLOBAL PROPERTY CBFSTL_MODULE_TARGETS)
target_link_libraries(cbfstl INTERFACE ${_cbfstl_built})
set_target_properties(cbfstl PROPERTIES EXPORT_NAME cbfstl)

if(CBFSTL_BUILD_TESTS)
  enable_testing()
endif()

if(CBFSTL_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/cbfstl/CMakeLists.txt)
  add_subdirectory(apps/cbfstl)
endif()

if(CBFSTL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(CBFSTL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(CBFSTL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(CBFSTL_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

include(CbfstlInstall)
