// Loading a suite file (docs/suite.md): the base scenario, the sources of episodes (scenes,
// scenario files, or the base alone) crossed with the `vary:` grid, each episode checked.

#include "cbfstl/io/scenario/suite.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "cbfstl/sim/detection.hpp"
#include "cbfstl/stl/barrier.hpp"
#include "cbfstl/stl/preflight.hpp"
#include "io/scenario/suite_scenes.hpp"
#include "io/scenario/suite_tree.hpp"
#include "io/scenario/yaml_sections.hpp"
#include "io/scenario/yaml_writer.hpp"

namespace cbfstl::io {
namespace {

using internal::MapReader;
using internal::YamlContext;

/// The one parameter that only repeats an episode (is left out of its group).
constexpr std::string_view kSeedKey = "sim.seed";

/// One `vary:` entry.
struct VaryKey {
  std::string path;
  std::vector<std::string> parts;
  YAML::Node key;
  /// The values as the suite wrote them (checked, named in ids and messages).
  std::vector<YAML::Node> values;
  /// The same with their relative paths made absolute, for the episodes' text.
  std::vector<YAML::Node> absolute_values;
};

/// A scenario file of `scenarios:`.
struct ScenarioSource {
  std::string name;
  YAML::Node tree;           ///< as read (checked, positioned messages)
  YAML::Node absolute_tree;  ///< with absolute paths, for the episodes' text
  YAML::Node node;
};

/// An episode being built: its tree (its own nodes: see episode_tree), the node it came from
/// (for messages).
struct Draft {
  Episode episode;
  YAML::Node tree;
  YAML::Node origin;
  bool guiding = false;
};

/// An episode made (its text written and checked, its tree gone) and the node it came from.
struct Made {
  Episode episode;
  YAML::Node origin;
};

std::string sanitize(std::string_view text) {
  std::string out;
  for (const char c : text) {
    out +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ? c : '_';
  }
  return out;
}

// `seed1`, `max_speed0.5`, `model_replay`: the key's last part and the value.
std::string id_part(const VaryKey& key, const YAML::Node& value) {
  const std::string text = sanitize(internal::value_text(value));
  const bool letter = !text.empty() && std::isalpha(static_cast<unsigned char>(text.front()));
  return key.parts.back() + (letter ? "_" : "") + text;
}

std::string padded(long value, int width) {
  std::string text = std::to_string(value);
  if (static_cast<int>(text.size()) < width) {
    text.insert(0, static_cast<std::size_t>(width) - text.size(), '0');
  }
  return text;
}

// A deep copy of `tree` in a node pool of its own. yaml-cpp (0.7) keeps the nodes of a document
// and of every tree that shares a node with it in one pool, merged on each insertion and freed
// only with the last of them: episode trees built on the shared base tree made one pool that
// grew with every episode (copied on each edit: quadratic time, and memory for all of them to
// the end). An episode built on its own copy owns its pool, which goes with it. Copies carry
// no position, so only trees that are no longer checked against the suite are copied.
YAML::Node own_copy(const YAML::Node& tree) { return YAML::Clone(tree); }

// Every combination of one value per key (the first key varies slowest).
std::vector<std::vector<std::size_t>> grid(const std::vector<VaryKey>& keys) {
  std::vector<std::vector<std::size_t>> points{{}};
  for (const VaryKey& key : keys) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& point : points) {
      for (std::size_t i = 0; i < key.values.size(); ++i) {
        next.push_back(point);
        next.back().push_back(i);
      }
    }
    points = std::move(next);
  }
  return points;
}

class SuiteLoader {
 public:
  SuiteLoader(std::string file_name, std::filesystem::path directory)
      : file_name_(file_name.empty() ? "suite" : std::move(file_name)),
        directory_(std::move(directory)),
        context_(file_name_) {}

  Suite load(std::string_view yaml) {
    const YAML::Node root = internal::parse_yaml(yaml, file_name_);
    context_.add_document(file_name_, directory_, root, yaml);
    MapReader top(context_, root, "");
    const YAML::Node name = top.get("name");
    const YAML::Node description = top.get("description");
    const YAML::Node base = top.get("base");
    const YAML::Node legs = top.get("legs");
    const YAML::Node scenes = top.get("scenes");
    const YAML::Node scenarios = top.get("scenarios");
    const YAML::Node vary = top.get("vary");
    top.finish();

    Suite suite;
    suite.name = name.IsDefined() ? internal::read_string(context_, name, "name")
                                  : std::filesystem::path(file_name_).stem().string();
    if (description.IsDefined()) {
      suite.description = internal::read_string(context_, description, "description");
    }
    read_base(base);
    GuidingLegSettings leg_defaults;
    {
      MapReader map(context_, legs, "legs");
      internal::read_leg_settings(map, leg_defaults);
      map.finish();
      try {
        leg_defaults.validate("legs");
      } catch (const Error& e) {
        context_.rethrow(e, "legs", map.position());
      }
    }
    std::vector<internal::SceneSource> scene_sources;
    internal::for_each_item(
        context_, scenes, "scenes",
        [&](const YAML::Node& item, const std::string& path, std::size_t) {
          scene_sources.push_back(internal::read_scene(context_, item, path, leg_defaults));
        });
    internal::for_each_item(context_, scenarios, "scenarios",
                            [&](const YAML::Node& item, const std::string& path, std::size_t) {
                              scenario_sources_.push_back(read_scenario_file(item, path));
                            });
    read_vary(vary);
    if (scene_sources.empty() && scenario_sources_.empty() && !base.IsDefined()) {
      context_.fail_at(root, "a suite needs a base:, scenes: or scenarios:");
    }

    // Each vary key with each of its values on every source, so that a bad key or value is
    // named where the suite writes it.
    if (scenario_sources_.empty() || !scene_sources.empty()) check_vary(base_tree_);
    for (const ScenarioSource& source : scenario_sources_) check_vary(source.tree);

    // Each episode is made (written, checked, its tree dropped) as soon as it is drafted: a
    // tree is ~100 KB of yaml-cpp nodes, so holding every draft until the end made the
    // loading's memory grow with the number of episodes.
    suite_name_ = suite.name;
    for (const std::vector<std::size_t>& point : grid(vary_)) {
      for (const internal::SceneSource& scene : scene_sources) add_scene(scene, point);
      for (const ScenarioSource& source : scenario_sources_) {
        Draft draft;
        draft.tree.reset(overridden(own_copy(source.absolute_tree), point));
        draft.origin = source.node;
        draft.episode.parameters = {{"scenario", source.name}};
        draft.episode.id = source.name;
        finish_draft(draft, point);
        make(draft);
      }
      if (scene_sources.empty() && scenario_sources_.empty()) {
        Draft draft;
        draft.tree.reset(overridden(own_copy(base_absolute_), point));
        draft.origin = base;
        finish_draft(draft, point);
        make(draft);
      }
    }
    // Sorted through indices: assigning a YAML::Node rebinds the node it shares (yaml-cpp),
    // so the origins are never assigned or swapped.
    std::vector<std::size_t> order(made_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return made_[a].episode.id < made_[b].episode.id;
    });
    for (std::size_t i = 1; i < order.size(); ++i) {
      const Made& made = made_[order[i]];
      if (made.episode.id == made_[order[i - 1]].episode.id) {
        context_.fail_at(made.origin, "two episodes are named '" + made.episode.id +
                                          "' (values that read alike?)");
      }
    }
    std::string all;
    for (const std::size_t i : order) {
      Episode& episode = made_[i].episode;
      all += episode.id;
      all += '\0';
      all += episode.yaml;
      all += '\0';
      suite.episodes.push_back(std::move(episode));
    }
    suite.fingerprint = fingerprint_text(all);
    return suite;
  }

 private:
  void read_base(const YAML::Node& base) {
    std::vector<std::filesystem::path> chain;
    if (!base.IsDefined() || base.IsNull()) {
      base_tree_.reset(YAML::Node(YAML::NodeType::Map));
      base_absolute_.reset(YAML::Node(YAML::NodeType::Map));
      return;
    }
    if (base.IsScalar()) {
      base_tree_.reset(read_file_tree(base, "base"));
    } else if (base.IsMap()) {
      base_tree_.reset(internal::resolve_extends(context_, base, directory_, chain));
    } else {
      context_.fail(base, "base", "expected a scenario file or a scenario map");
    }
    // Checked alone first, so that its own errors are named as such.
    YamlContext check = context_;
    (void)internal::read_scenario(check, base_tree_, file_name_);
    base_absolute_.reset(own_copy(internal::with_absolute_paths(context_, base_tree_)));
  }

  YAML::Node read_file_tree(const YAML::Node& node, const std::string& path) {
    const std::filesystem::path file =
        internal::resolve(context_.directory_of(node), internal::read_string(context_, node, path));
    std::string text;
    try {
      text = internal::read_regular_file(file, "scenario file");
    } catch (const Error& e) {
      context_.fail(node, path, e.what());
    }
    std::error_code ec;
    std::vector<std::filesystem::path> chain{std::filesystem::weakly_canonical(file, ec)};
    const YAML::Node document = internal::parse_yaml(text, file.string());
    context_.add_document(file.string(), file.parent_path(), document, text);
    const YAML::Node tree =
        internal::resolve_extends(context_, document, file.parent_path(), chain);
    if (!tree.IsMap()) context_.fail(node, path, "the scenario file is not a map of keys");
    return internal::remove_path(internal::remove_path(tree, {"name"}), {"description"});
  }

  ScenarioSource read_scenario_file(const YAML::Node& item, const std::string& path) {
    ScenarioSource source;
    source.node = item;
    source.tree.reset(read_file_tree(item, path));
    source.name = sanitize(std::filesystem::path(item.Scalar()).stem().string());
    YamlContext check = context_;
    (void)internal::read_scenario(check, source.tree, item.Scalar());
    source.absolute_tree.reset(own_copy(internal::with_absolute_paths(context_, source.tree)));
    return source;
  }

  void read_vary(const YAML::Node& vary) {
    if (!vary.IsDefined() || vary.IsNull()) return;
    if (!vary.IsMap()) context_.fail(vary, "vary", "expected a map: key.path: [values]");
    for (const auto& entry : vary) {
      VaryKey key;
      key.key = entry.first;
      key.path = internal::read_string(context_, entry.first, "vary");
      key.parts = internal::split_key_path(key.path);
      for (const std::string& part : key.parts) {
        if (part.empty() || part.find('[') != std::string::npos) {
          context_.fail_at(entry.first, "vary." + key.path +
                                            ": expected a key path of map keys, e.g. "
                                            "controller.max_speed");
        }
      }
      for (const VaryKey& other : vary_) {
        if (other.path == key.path)
          context_.fail_at(entry.first, "vary." + key.path + ": repeated");
      }
      if (!entry.second.IsSequence() || entry.second.size() == 0) {
        context_.fail(entry.second, "vary." + key.path, "expected a non-empty list of values");
      }
      for (const YAML::Node& value : entry.second) {
        key.values.push_back(value);
        // The value placed at its path in an empty scenario, its paths made absolute (against
        // the suite's directory, which wrote it), and taken back out.
        YAML::Node placed = internal::with_absolute_paths(
            context_, internal::set_path(YAML::Node(YAML::NodeType::Map), key.parts, value));
        for (const std::string& part : key.parts) placed.reset(internal::child(placed, part));
        key.absolute_values.push_back(own_copy(placed));
      }
      vary_.push_back(std::move(key));
    }
  }

  // Loads `tree` with each vary value in turn. An error the scenario loader cannot place in a
  // file (an unknown key: the key was made here) is placed at the vary key.
  void check_vary(const YAML::Node& tree) {
    for (const VaryKey& key : vary_) {
      for (const YAML::Node& value : key.values) {
        YamlContext check = context_;
        try {
          (void)internal::read_scenario(check, internal::merge_at(tree, key.parts, value),
                                        file_name_);
        } catch (const Error& e) {
          const std::string message = e.what();
          const std::string unplaced = file_name_ + ": ";
          if (message.starts_with(unplaced)) {
            context_.fail_at(key.key, "vary." + key.path + ": " + message.substr(unplaced.size()));
          }
          throw;
        }
      }
    }
  }

  // `tree` (an episode's own) with the grid point's values (copies of them, with absolute
  // paths) merged in.
  YAML::Node overridden(const YAML::Node& tree, const std::vector<std::size_t>& point) const {
    YAML::Node out = tree;
    for (std::size_t k = 0; k < vary_.size(); ++k) {
      out.reset(
          internal::merge_at(out, vary_[k].parts, own_copy(vary_[k].absolute_values[point[k]])));
    }
    return out;
  }

  void add_scene(const internal::SceneSource& scene, const std::vector<std::size_t>& point) {
    // The settings of this point, once (the windows and every leg start from them).
    const YAML::Node settings = overridden(own_copy(base_absolute_), point);
    // The windows depend on the settings (v_max, the barrier) only: found once per set.
    const std::string key =
        internal::yaml_text(settings) + "\n" + std::to_string(scene.legs.length) + " " +
        std::to_string(scene.legs.start_offset) + " " + std::to_string(scene.legs.reach_tolerance) +
        " " + std::to_string(scene.legs.tail_time) + " " + std::to_string(scene.legs.window_factor);
    auto found = tasks_.find(key);
    if (found == tasks_.end()) {
      try {
        found = tasks_.emplace(key, internal::guiding_task(settings, scene.legs)).first;
      } catch (const Error& e) {
        context_.fail_at(scene.node, "scene " + scene.name + ": " + e.what());
      }
    }
    const internal::GuidingTask& task = found->second;
    const std::vector<GuidingLeg> legs = guiding_legs(scene.extent, scene.legs);
    const Eigen::Vector2d size = scene.extent.high - scene.extent.low;
    if (legs.empty()) {
      context_.fail_at(scene.node,
                       "scene " + scene.name + ": no leg of " +
                           internal::value_text(internal::number_node(scene.legs.length)) +
                           " m fits the scene's extent (" +
                           internal::value_text(internal::number_node(size.x())) + " x " +
                           internal::value_text(internal::number_node(size.y())) +
                           " m): no episode");
    }
    const std::vector<double> times =
        leg_start_times(scene.extent, task.duration, scene.legs.start_times);
    if (times.empty()) {
      context_.fail_at(scene.node, "scene " + scene.name + ": the recording (" +
                                       internal::value_text(internal::number_node(
                                           scene.extent.last_time - scene.extent.first_time)) +
                                       " s) is shorter than one episode (" +
                                       internal::value_text(internal::number_node(task.duration)) +
                                       " s): no episode");
    }
    // A start may move on until the robot's start is clear, by less than half the spacing of
    // the start times: the episodes keep their order and their ids stay apart.
    const double spacing = times.size() > 1 ? times[1] - times[0] : 2.0 * kMaxStartShift;
    const double shift = std::min(kMaxStartShift, 0.5 * spacing - 0.1);
    const double last_start = scene.extent.last_time - task.duration;
    // Every episode replaces the same parts of the settings (world, starts, people,
    // specification, guiding phase, duration; make_guiding_episode overwrites each in place),
    // so they are replaced once here, and each episode copies a tree without the base
    // scenario's world and people: copying the settings was a quarter of the loading.
    YAML::Node leg_base = own_copy(settings);
    internal::make_guiding_episode(leg_base, scene, legs.front(), times.front(), task);
    for (const GuidingLeg& leg : legs) {
      const double degrees = leg.direction * 180.0 / std::numbers::pi;
      for (const double spread : times) {
        const double start =
            scene.legs.start_clearance > 0.0
                ? clear_start_time(scene.recording, leg.robot.head<2>(), scene.legs.start_clearance,
                                   spread, std::min(spread + shift, last_start))
                : spread;
        Draft draft;
        draft.guiding = true;
        draft.origin = scene.node;
        YAML::Node tree = own_copy(leg_base);
        internal::make_guiding_episode(tree, scene, leg, start, task);
        draft.tree.reset(overridden(tree, point));
        const long rounded_degrees = std::lround(degrees) % 360;
        draft.episode.id =
            scene.name + "-d" + padded(rounded_degrees, 3) + "-t" + padded(std::lround(start), 4);
        draft.episode.parameters = {
            {"scene", scene.name},
            {"direction_deg",
             internal::value_text(internal::number_node(std::round(degrees * 100.0) / 100.0))},
            {"start_s", internal::value_text(internal::number_node(start))}};
        finish_draft(draft, point);
        make(draft);
      }
    }
  }

  // The episode's last keys, its text, its check; its tree goes now, not with the suite.
  void make(Draft& draft) {
    // No wall-clock step times: an episode's summary is then the same on every run.
    internal::assign_path(draft.tree, {"sim", "record_step_time"}, YAML::Node("false"));
    internal::assign_path(draft.tree, {"name"}, YAML::Node(draft.episode.id));
    internal::assign_path(draft.tree, {"description"},
                          YAML::Node(describe(suite_name_, draft.episode)));
    draft.episode.yaml = internal::yaml_text(draft.tree);
    check_episode(draft);
    draft.tree.reset();
    made_.push_back(Made{std::move(draft.episode), draft.origin});
  }

  // The vary parameters: into the id, the parameters and the group.
  void finish_draft(Draft& draft, const std::vector<std::size_t>& point) const {
    Episode& episode = draft.episode;
    std::string group;
    for (const auto& [name, value] : episode.parameters) {
      if (name == "scene" || name == "scenario") group = name + "=" + value;
    }
    for (std::size_t k = 0; k < vary_.size(); ++k) {
      const VaryKey& key = vary_[k];
      const YAML::Node& value = key.values[point[k]];
      episode.id += (episode.id.empty() ? "" : "-") + id_part(key, value);
      episode.parameters.emplace_back(key.path, internal::value_text(value));
      if (key.path != kSeedKey) {
        group += (group.empty() ? "" : " ") + key.path + "=" + internal::value_text(value);
      }
    }
    if (episode.id.empty()) episode.id = "base";  // the base alone, nothing varied
    episode.group = group.empty() ? "all" : group;
  }

  static std::string describe(const std::string& suite, const Episode& episode) {
    std::string text = "episode " + episode.id + " of suite " + suite;
    for (std::size_t i = 0; i < episode.parameters.size(); ++i) {
      text += (i == 0 ? ": " : ", ") + episode.parameters[i].first + " = " +
              episode.parameters[i].second;
    }
    return text;
  }

  // Reads the episode's tree (the text it was written to holds the same values, without its
  // track files, read once per scene already) and, for a guiding episode, checks the user's
  // detection at the start and the pre-flight check. The tree, not its text: writing and
  // parsing it again was a third of the suite's loading.
  // Called once its text is made: its tree loses the tracks here.
  void check_episode(Draft& draft) const {
    const std::string where = "episode " + draft.episode.id + ": ";
    Scenario scenario;
    try {
      const std::string name = draft.episode.id + ".yaml";
      YamlContext context(name);
      internal::erase_path(draft.tree, {"pedestrians", "tracks"});
      scenario = internal::read_scenario(context, draft.tree, name);
    } catch (const Error& e) {
      context_.fail_at(draft.origin, where + e.what());
    }
    if (!draft.guiding) return;
    const sim::Detector detector(scenario.user.detection);
    if (!detector.detectable(scenario.robot.initial, scenario.user.initial.position)) {
      context_.fail_at(draft.origin, where +
                                         "the user does not start within detection range of "
                                         "the robot (follower slot outside user.detection)");
    }
    stl::SpecificationBarrier barrier(scenario.specification.parsed, scenario.barrier);
    const stl::PreflightReport report = stl::preflight(barrier, scenario.robot.initial.head<2>());
    if (!report.ok()) {
      context_.fail_at(draft.origin, where + "pre-flight check failed: " + report.errors.front());
    }
  }

  std::string file_name_;
  std::filesystem::path directory_;
  YamlContext context_;
  YAML::Node base_tree_;      ///< as read (checked, positioned messages)
  YAML::Node base_absolute_;  ///< with absolute paths, in its own pool (own_copy)
  std::vector<ScenarioSource> scenario_sources_;
  std::vector<VaryKey> vary_;
  std::map<std::string, internal::GuidingTask> tasks_;
  std::string suite_name_;  ///< for the episodes' descriptions
  std::vector<Made> made_;  ///< in the order made; sorted by id at the end
};

}  // namespace

std::string fingerprint_text(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex(16, '0');
  for (int i = 15; i >= 0; --i) {
    hex[static_cast<std::size_t>(i)] = kDigits[hash & 0xF];
    hash >>= 4;
  }
  return hex;
}

Suite load_suite(const std::filesystem::path& path) {
  const std::string text = internal::read_regular_file(path, "suite file");
  Suite suite = SuiteLoader(path.string(), path.parent_path()).load(text);
  suite.source = path;
  return suite;
}

Suite load_suite_text(std::string_view yaml, std::string_view name_for_errors,
                      const std::filesystem::path& base_directory) {
  return SuiteLoader(std::string(name_for_errors), base_directory).load(yaml);
}

Scenario load_episode(const Episode& episode) {
  return load_scenario_text(episode.yaml, episode.id + ".yaml");
}

}  // namespace cbfstl::io
