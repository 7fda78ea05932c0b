# The cbfstl command-line tool: a thin main over the library; one file per subcommand.
# (Target cbfstl_cli, binary `cbfstl`: the name cbfstl is the umbrella library.)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# The reference scenario is compiled into the binary (`cbfstl run` with no argument).
set(_reference ${PROJECT_SOURCE_DIR}/scenarios/reference.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_reference})
file(READ ${_reference} CBFSTL_REFERENCE_YAML)
configure_file(reference_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/reference_scenario.cpp @ONLY)

add_executable(cbfstl_cli main.cpp monitor_command.cpp validate_command.cpp run_command.cpp
                          report_command.cpp video_options.cpp lsan_suppressions.cpp
                          ${CMAKE_CURRENT_BINARY_DIR}/reference_scenario.cpp)
target_include_directories(cbfstl_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(cbfstl_cli PROPERTIES OUTPUT_NAME cbfstl)
target_link_libraries(cbfstl_cli PRIVATE cbfstl::stl cbfstl::io cbfstl::report cbfstl::video CLI11::CLI11 fmt::fmt cbfstl_warnings)
target_compile_definitions(cbfstl_cli PRIVATE CBFSTL_VERSION="${PROJECT_VERSION}")
install(TARGETS cbfstl_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
