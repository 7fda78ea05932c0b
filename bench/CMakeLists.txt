# Every bench/<module>_<name>_bench.cpp is one Google Benchmark executable, bench_<module>_<name>,
# built when its module is part of the build.
find_package(benchmark REQUIRED)
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS _benches)
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${stem})
  string(REGEX MATCH "^[a-z0-9]+" module ${name})
  if(NOT TARGET cbfstl_${module})
    continue()
  endif()
  add_executable(bench_${name} ${source})
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src
                                                   ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_${name} PRIVATE ${CBFSTL_MODULE_TARGETS} benchmark::benchmark
                                              cbfstl_warnings)
  target_compile_definitions(bench_${name} PRIVATE CBFSTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The whole-command benchmarks spawn the tool built here.
foreach(bench bench_io_run bench_io_batch)
  if(TARGET ${bench} AND TARGET cbfstl_cli)
    target_compile_definitions(${bench} PRIVATE CBFSTL_CLI="$<TARGET_FILE:cbfstl_cli>")
    add_dependencies(${bench} cbfstl_cli)
  endif()
endforeach()
