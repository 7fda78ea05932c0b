# A robot integrator's project: the control core alone, from an installed cbfstl, with Eigen as
# the one outside package (integration.install_core_alone).
cmake_minimum_required(VERSION 3.25)
project(cbfstl_control_consumer LANGUAGES CXX)
find_package(cbfstl 0.1 REQUIRED COMPONENTS control)
add_executable(control_consumer main.cpp)
target_link_libraries(control_consumer PRIVATE cbfstl::control)
