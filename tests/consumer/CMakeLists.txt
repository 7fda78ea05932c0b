# A project outside the tree that uses an installed cbfstl, every module, through find_package.
cmake_minimum_required(VERSION 3.25)
project(cbfstl_consumer LANGUAGES CXX)
find_package(cbfstl 0.1 REQUIRED COMPONENTS control io report video)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cbfstl::cbfstl cbfstl::io cbfstl::report cbfstl::video)
