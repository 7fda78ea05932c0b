cmake_minimum_required(VERSION 3.25)
project(cbfstl VERSION 0.1.0 DESCRIPTION "STL + control barrier function social navigation"
        LANGUAGES CXX)

set(CBFSTL_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CBFSTL_TOP_LEVEL ON)
endif()

# The control core (model, qp, cbf, control), the specification language (stl) and the
# simulator (sim) need Eigen only and are always built. Each optional module names what it
# adds; what builds on a module that is off is off too (cmake_dependent_option).
include(CMakeDependentOption)
option(CBFSTL_BUILD_IO "Build io: scenario files, traces, summaries (yaml-cpp, nlohmann_json)" ON)
cmake_dependent_option(CBFSTL_BUILD_REPORT
  "Build report: report.html (the npm packages in web/node_modules)" ON CBFSTL_BUILD_IO OFF)
cmake_dependent_option(CBFSTL_BUILD_VIDEO "Build video: a run as a video (Cairo)" ON
  CBFSTL_BUILD_IO OFF)
cmake_dependent_option(CBFSTL_BUILD_APPS "Build the cbfstl command-line tool (io, report)"
  ${CBFSTL_TOP_LEVEL} "CBFSTL_BUILD_IO;CBFSTL_BUILD_REPORT" OFF)
cmake_dependent_option(CBFSTL_BUILD_TESTS "Build the test suite (every module)" ${CBFSTL_TOP_LEVEL}
  "CBFSTL_BUILD_IO;CBFSTL_BUILD_REPORT;CBFSTL_BUILD_VIDEO" OFF)
option(CBFSTL_BUILD_EXAMPLES "Build the examples (examples/, a find_package project) here"
       ${CBFSTL_TOP_LEVEL})
cmake_dependent_option(CBFSTL_BUILD_BENCH "Build the Google Benchmark suite" OFF CBFSTL_BUILD_IO
  OFF)
cmake_dependent_option(CBFSTL_BUILD_PYTHON
  "Build the Python package (python/, io) where Python 3 and pybind11 are found"
  ${CBFSTL_TOP_LEVEL} CBFSTL_BUILD_IO OFF)
option(CBFSTL_WERROR "Treat warnings of cbfstl's own targets as errors" OFF)
option(CBFSTL_QP_SCALAR_SCAN
  "qp: scan the rows one at a time, without the SSE2 vector extension (the portable path)" OFF)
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
# model, qp <- cbf <- control; stl; control, stl <- sim <- io <- report, video <- apps; io is
# four libraries in its own order (src/io/CMakeLists.txt) that cbfstl::io links as one.
# A plain variable, not a cache entry: a cached list would keep an existing build directory
# on the modules it was first configured with.
set(CBFSTL_MODULES model qp stl cbf control sim)
foreach(module io report video)
  string(TOUPPER ${module} option)
  if(CBFSTL_BUILD_${option})
    list(APPEND CBFSTL_MODULES ${module})
  endif()
endforeach()
foreach(module IN LISTS CBFSTL_MODULES)
  add_subdirectory(src/${module})
endforeach()

# Umbrella target: cbfstl::cbfstl is what include/cbfstl/cbfstl.hpp declares, the control core,
# the specification language and its barrier (sim::SpecBarrier); it needs Eigen only. io,
# report and video are linked by name.
add_library(cbfstl INTERFACE)
add_library(cbfstl::cbfstl ALIAS cbfstl)
target_link_libraries(cbfstl INTERFACE cbfstl::control cbfstl::stl cbfstl::sim)
set_target_properties(cbfstl PROPERTIES EXPORT_NAME cbfstl)
# Every module that is built, for the tests and benchmarks.
get_property(CBFSTL_MODULE_TARGETS GLOBAL PROPERTY CBFSTL_MODULE_TARGETS)

if(CBFSTL_BUILD_TESTS)
  enable_testing()
endif()

if(CBFSTL_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/cbfstl/CMakeLists.txt)
  add_subdirectory(apps/cbfstl)
endif()

if(CBFSTL_BUILD_EXAMPLES)
  include(CbfstlInTreePackage)  # find_package(cbfstl) inside this build finds these targets
  add_subdirectory(examples)
  # Built here, they get the warnings of cbfstl's own targets (a copy elsewhere has its own).
  get_property(_example_targets DIRECTORY examples PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS _example_targets)
    target_link_libraries(${target} PRIVATE cbfstl_warnings)
  endforeach()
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
