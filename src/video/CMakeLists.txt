# The video of a run: Cairo draws the frames, the ffmpeg program (not linked) encodes them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json REQUIRED)
file(GLOB video_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cbfstl_add_module(video SOURCES ${video_sources}
  DEPS cbfstl::io cbfstl::stl
  PRIVATE_DEPS PkgConfig::CAIRO nlohmann_json::nlohmann_json)
