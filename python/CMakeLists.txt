# The Python package `cbfstl` (docs/python.md): the extension module cbfstl._core (pybind11)
# and the pure-Python files beside it, assembled in the build directory's python/cbfstl so
# that PYTHONPATH=BUILD/python imports the build tree's package.

# An ASan/UBSan-instrumented extension cannot be loaded into the (uninstrumented) system
# python without preloading the sanitizer runtime, so the sanitize build skips the module.
if(CBFSTL_SANITIZE)
  message(STATUS "cbfstl: Python module skipped (CBFSTL_SANITIZE is set)")
  return()
endif()

# Debian's interpreter: the apt packages (numpy, pytest, ...) are installed for it, whatever
# other python (pyenv, conda) comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "cbfstl: Python module skipped (needs Python 3 development files and "
                 "pybind11: apt-get install python3-dev pybind11-dev)")
  return()
endif()
find_package(yaml-cpp REQUIRED)  # settings from Python dicts go through io's YAML reader

set(_source_dir ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(_package_dir ${CMAKE_CURRENT_BINARY_DIR}/cbfstl)
file(GLOB _module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(cbfstl_python MODULE ${_module_sources})
target_include_directories(cbfstl_python PRIVATE ${_source_dir}/src
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cbfstl_python PRIVATE cbfstl::io yaml-cpp cbfstl_warnings)
target_compile_features(cbfstl_python PRIVATE cxx_std_20)
set_target_properties(cbfstl_python PROPERTIES OUTPUT_NAME _core
                                               LIBRARY_OUTPUT_DIRECTORY ${_package_dir})

# The pure-Python files, copied next to the module at build time.
file(GLOB _package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cbfstl/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/cbfstl/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/cbfstl/py.typed)
set(_copied "")
foreach(file IN LISTS _package_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${_package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${_package_dir}/${name}
                     DEPENDS ${file} VERBATIM)
  list(APPEND _copied ${_package_dir}/${name})
endforeach()
add_custom_target(cbfstl_python_files ALL DEPENDS ${_copied})
add_dependencies(cbfstl_python cbfstl_python_files)

# cmake --install: the package into CBFSTL_PYTHON_INSTALL_DIR (relative to the prefix).
# Debian's python reads PREFIX/lib/python3.X/dist-packages (for the default prefix /usr/local),
# others PREFIX/lib/python3.X/site-packages.
set(_site site-packages)
if(Python3_SITEARCH MATCHES "dist-packages$")
  set(_site dist-packages)
endif()
set(CBFSTL_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_site}"
    CACHE STRING "Where cmake --install puts the Python package cbfstl (relative to the prefix)")
install(TARGETS cbfstl_python LIBRARY DESTINATION ${CBFSTL_PYTHON_INSTALL_DIR}/cbfstl
        COMPONENT python)
install(FILES ${_package_files} DESTINATION ${CBFSTL_PYTHON_INSTALL_DIR}/cbfstl COMPONENT python)

# The pytest suite (python/tests), run with the build tree's package.
if(CBFSTL_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CBFSTL_SOURCE_DIR=${_source_dir};CBFSTL_BINARY_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg")
endif()
