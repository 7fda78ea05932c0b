# Every tests/<kind>/<name>_test.cpp becomes one executable and one ctest test, <kind>.<name>,
# labelled <kind>. Files in tests/support/ form a helper library every test links.
find_package(GTest REQUIRED)
set(CBFSTL_TEST_GLOB "*" CACHE STRING "Test files to build, as a glob on the file stem")

file(GLOB _support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(cbfstl_test_support STATIC ${_support_sources}
            ${CMAKE_CURRENT_SOURCE_DIR}/support/empty.cpp)
target_include_directories(cbfstl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cbfstl_test_support PUBLIC cbfstl::cbfstl GTest::gtest GTest::gmock
                                          PRIVATE cbfstl_warnings)
target_compile_definitions(cbfstl_test_support PUBLIC
  CBFSTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CBFSTL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

foreach(kind unit property reference integration)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${CBFSTL_TEST_GLOB}_test.cpp)
  foreach(source IN LISTS _tests)
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "_test$" "" name ${stem})
    set(target test_${kind}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE cbfstl_test_support GTest::gtest_main cbfstl_warnings)
    add_test(NAME ${kind}.${name} COMMAND ${target})
    set_tests_properties(${kind}.${name} PROPERTIES LABELS ${kind} TIMEOUT 900)
  endforeach()
endforeach()

# Scripted tests (shell) live beside the kind they belong to: tests/<kind>/<name>.test.sh,
# run with the build directory and the source directory as arguments.
foreach(kind unit property reference integration)
  file(GLOB _scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${CBFSTL_TEST_GLOB}.test.sh)
  foreach(script IN LISTS _scripts)
    get_filename_component(fname ${script} NAME)
    string(REGEX REPLACE "\\.test\\.sh$" "" name ${fname})
    add_test(NAME ${kind}.${name}
             COMMAND bash ${script} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(${kind}.${name} PROPERTIES LABELS ${kind} TIMEOUT 900)
  endforeach()
endforeach()
