find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)  # run_scenario writes its files on two more threads
# Every source of the module (scenario loader, tracks, run outputs, QP log).
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cbfstl_add_module(io SOURCES ${io_sources}
  DEPS cbfstl::sim cbfstl::stl cbfstl::qp nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp Threads::Threads)
