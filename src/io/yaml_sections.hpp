#pragma once
// The readers of the scenario file's top-level sections (format: docs/scenario.md). Each
// fills its part of the Scenario and validates it, throwing positioned cbfstl::Errors.

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "cbfstl/io/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace cbfstl::io::internal {

/// `world:` into scenario.world and scenario.vocabulary.
void read_world(YamlContext& context, const YAML::Node& node, Scenario& scenario);
/// `pedestrians:` into scenario.crowd and scenario.track_sources; relative track file paths
/// resolve against `base`.
void read_pedestrians(YamlContext& context, const YAML::Node& node,
                      const std::filesystem::path& base, Scenario& scenario);
/// `specification:` into scenario.specification, parsed against scenario.vocabulary.
void read_specification(YamlContext& context, const YAML::Node& node,
                        const std::filesystem::path& base, Scenario& scenario);

/// `base / path` unless path is absolute.
[[nodiscard]] std::filesystem::path resolve(const std::filesystem::path& base,
                                            const std::filesystem::path& path);
/// The whole content of a regular file; throws cbfstl::Error `PATH: cannot read WHAT` (also
/// for devices and directories, so that a scenario cannot make the loader read forever).
[[nodiscard]] std::string read_regular_file(const std::filesystem::path& path,
                                            const std::string& what);

}  // namespace cbfstl::io::internal
