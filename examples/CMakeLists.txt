# The examples: short programs over the public API, each NN_name.cpp one idea. A project of
# its own, written against an installed cbfstl, so that it can be copied as it is:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<cbfstl prefix>
#   cmake --build build-examples && ctest --test-dir build-examples
# Inside the cbfstl build (CBFSTL_BUILD_EXAMPLES) the same find_package finds the build's own
# targets (cmake/CbfstlInTreePackage.cmake), and integration.install_consumer builds this
# directory against an install.
cmake_minimum_required(VERSION 3.25)
project(cbfstl_examples LANGUAGES CXX)

# cbfstl::cbfstl (cbfstl/cbfstl.hpp) needs these modules, and they need Eigen alone.
find_package(cbfstl 0.1 REQUIRED COMPONENTS control stl sim)

enable_testing()
file(GLOB _examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cpp)
foreach(source IN LISTS _examples)
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE cbfstl::cbfstl)
  # The exit status says whether the example did what its comment says.
  add_test(NAME example.${name} COMMAND example_${name})
  set_tests_properties(example.${name} PROPERTIES LABELS example TIMEOUT 300)
endforeach()
