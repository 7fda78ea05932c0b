# A project that only reads scenario files: io's scenario part alone, from an installed cbfstl
# (integration.install_consumer checks that it links none of io's later parts).
cmake_minimum_required(VERSION 3.25)
project(cbfstl_io_scenario_consumer LANGUAGES CXX)
find_package(cbfstl 0.1 REQUIRED COMPONENTS io_scenario)
add_executable(io_scenario_consumer main.cpp)
target_link_libraries(io_scenario_consumer PRIVATE cbfstl::io_scenario)
