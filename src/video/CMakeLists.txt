# The video of a run: Cairo draws the frames, the ffmpeg program (not linked) encodes them.
file(GLOB video_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cbfstl_add_module(video SOURCES ${video_sources}
  DEPS cbfstl::io cbfstl::stl
  PRIVATE_DEPS PkgConfig::CAIRO nlohmann_json::nlohmann_json
  PACKAGES nlohmann_json
  PKG_CONFIG cairo)
