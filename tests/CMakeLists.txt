# Every tests/<kind>/<name>_test.cpp becomes one executable and one ctest test, <kind>.<name>,
# labelled <kind>.
find_package(GTest REQUIRED)
set(CBFSTL_TEST_GLOB "*" CACHE STRING "Test files to build, as a glob on the file stem")

# tests/support/<module>_*.cpp form one helper library per module, cbfstl_test_support_<module>;
# a test tests/<kind>/<module>_<name>_test.cpp links its module's helpers only, so one module's
# helpers never break another module's tests.
add_library(cbfstl_test_support INTERFACE)
target_include_directories(cbfstl_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cbfstl_test_support INTERFACE ${CBFSTL_MODULE_TARGETS} GTest::gtest GTest::gmock)
target_compile_definitions(cbfstl_test_support INTERFACE
  CBFSTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CBFSTL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

file(GLOB _support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
set(_support_modules "")
foreach(source IN LISTS _support_sources)
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX MATCH "^[a-z0-9]+" module ${stem})
  list(APPEND _support_modules ${module})
  list(APPEND _support_sources_${module} ${source})
endforeach()
list(REMOVE_DUPLICATES _support_modules)
foreach(module IN LISTS _support_modules)
  add_library(cbfstl_test_support_${module} STATIC ${_support_sources_${module}})
  target_link_libraries(cbfstl_test_support_${module} PUBLIC cbfstl_test_support
                                                      PRIVATE cbfstl_warnings)
endforeach()

# The counting allocator (tests/support/counting/) replaces the global operator new, so it is
# linked only into the tests that prove a hot path allocates nothing: those whose name contains
# `alloc`.
add_library(cbfstl_test_allocation_counter STATIC support/counting/allocation_counter.cpp)
target_compile_features(cbfstl_test_allocation_counter PRIVATE cxx_std_20)
target_link_libraries(cbfstl_test_allocation_counter PRIVATE cbfstl_warnings)
target_include_directories(cbfstl_test_allocation_counter PUBLIC support/counting)

function(cbfstl_link_test_support target stem)
  string(REGEX MATCH "^[a-z0-9]+" module ${stem})
  if(TARGET cbfstl_test_support_${module})
    target_link_libraries(${target} PRIVATE cbfstl_test_support_${module})
  else()
    target_link_libraries(${target} PRIVATE cbfstl_test_support)
  endif()
endfunction()

foreach(kind unit property reference integration)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${CBFSTL_TEST_GLOB}_test.cpp)
  foreach(source IN LISTS _tests)
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "_test$" "" name ${stem})
    set(target test_${kind}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE GTest::gtest_main cbfstl_warnings)
    cbfstl_link_test_support(${target} ${stem})
    if(stem MATCHES "alloc")
      target_link_libraries(${target} PRIVATE cbfstl_test_allocation_counter)
    endif()
    add_test(NAME ${kind}.${name} COMMAND ${target})
    set_tests_properties(${kind}.${name} PROPERTIES LABELS ${kind} TIMEOUT 900)
  endforeach()
endforeach()

# Tests of the command-line tool's own pieces (tests/unit/app_*): built from its sources.
if(TARGET test_unit_app_huge_page_heap)
  target_sources(test_unit_app_huge_page_heap PRIVATE ${PROJECT_SOURCE_DIR}/apps/cbfstl/huge_page_heap.cpp)
  target_include_directories(test_unit_app_huge_page_heap PRIVATE ${PROJECT_SOURCE_DIR}/apps/cbfstl)
endif()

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

# A test that holds wall-clock time to a budget runs alone, not beside the rest of a busy suite.
foreach(timed integration.report_large)
  if(TEST ${timed})
    set_tests_properties(${timed} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()
