# The io module in four libraries, one per directory, each depending only on those before it
# (the test integration.io_layers checks the includes) and linking only what it uses:
#   scenario/  cbfstl::io_scenario  loading scenario and suite files (YAML, extends, tracks,
#                                   guiding legs); the only part with yaml-cpp
#   analysis/  cbfstl::io_analysis  what a run is judged by: the trace's columns, events, the
#                                   verdict, the phase
#   outputs/   cbfstl::io_outputs   the files: writers and readers of a run's and a batch's
#                                   outputs (nlohmann_json)
#   run/       cbfstl::io_run       the composition root: run_scenario's build, simulate,
#                                   evaluate, write stages
# cbfstl::io links all four, for consumers that want the whole module.
function(cbfstl_io_sources part out)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

cbfstl_io_sources(scenario scenario_sources)
cbfstl_add_module(io_scenario SOURCES ${scenario_sources}
  DEPS cbfstl::sim cbfstl::stl cbfstl::qp nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp
  PACKAGES nlohmann_json yaml-cpp)

cbfstl_io_sources(analysis analysis_sources)
cbfstl_add_module(io_analysis SOURCES ${analysis_sources}
  DEPS cbfstl::io_scenario cbfstl::sim cbfstl::stl)

cbfstl_io_sources(outputs outputs_sources)
cbfstl_add_module(io_outputs SOURCES ${outputs_sources}
  DEPS cbfstl::io_analysis cbfstl::io_scenario cbfstl::sim cbfstl::stl cbfstl::qp
       nlohmann_json::nlohmann_json
  PACKAGES nlohmann_json)

cbfstl_io_sources(run run_sources)
cbfstl_add_module(io_run SOURCES ${run_sources}
  DEPS cbfstl::io_outputs cbfstl::io_analysis cbfstl::io_scenario cbfstl::control cbfstl::sim
       cbfstl::stl nlohmann_json::nlohmann_json
  PACKAGES nlohmann_json)

cbfstl_add_module_set(io PARTS scenario analysis outputs run)
