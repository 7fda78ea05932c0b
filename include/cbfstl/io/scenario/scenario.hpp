#pragma once
/// \file
/// A scenario: everything one run needs, read from one YAML file (format in docs/scenario.md).
/// The struct is plain data built from the library's settings structs; every field has the
/// settings struct's default unless the file says otherwise.

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cbfstl/control/settings.hpp"
#include "cbfstl/io/scenario/expectation.hpp"
#include "cbfstl/io/scenario/guiding_phase.hpp"
#include "cbfstl/io/scenario/tracks.hpp"
#include "cbfstl/model/omni3.hpp"
#include "cbfstl/model/robot_model.hpp"
#include "cbfstl/model/single_integrator.hpp"
#include "cbfstl/sim/crowd_models.hpp"
#include "cbfstl/sim/detection.hpp"
#include "cbfstl/sim/follower.hpp"
#include "cbfstl/sim/pedestrians.hpp"
#include "cbfstl/sim/runner.hpp"
#include "cbfstl/sim/world.hpp"
#include "cbfstl/stl/barrier_settings.hpp"
#include "cbfstl/stl/parser.hpp"
#include "cbfstl/stl/vocabulary.hpp"

namespace cbfstl::io {

/// Which robot model the run uses (`robot.model`).
enum class RobotModelKind { kOmni3, kSingleIntegrator };

/// How static obstacles enter the controller (method.md section 5, `controller.obstacle_mode`):
/// separate hard rows (the default: safety stays hard when the STL task is relaxed) or folded
/// into the STL barrier as always-tasks (the paper).
enum class ObstacleMode { kSeparate, kFolded };

inline constexpr std::array<std::pair<std::string_view, RobotModelKind>, 2> kRobotModelNames{
    {{"omni3", RobotModelKind::kOmni3}, {"single_integrator", RobotModelKind::kSingleIntegrator}}};
inline constexpr std::array<std::pair<std::string_view, ObstacleMode>, 2> kObstacleModeNames{
    {{"separate", ObstacleMode::kSeparate}, {"folded", ObstacleMode::kFolded}}};
inline constexpr std::array<std::pair<std::string_view, sim::EndBehavior>, 3> kEndBehaviorNames{
    {{"stand", sim::EndBehavior::kStand},
     {"disappear", sim::EndBehavior::kDisappear},
     {"continue", sim::EndBehavior::kContinue}}};
inline constexpr std::array<std::pair<std::string_view, sim::PedestrianModel>, 4>
    kPedestrianModelNames{{{"replay", sim::PedestrianModel::kReplay},
                           {"social_force", sim::PedestrianModel::kSocialForce},
                           {"reactive_replay", sim::PedestrianModel::kReactiveReplay},
                           {"none", sim::PedestrianModel::kNone}}};

/// `robot:` section.
struct RobotSpec {
  RobotModelKind model = RobotModelKind::kOmni3;
  model::Omni3Settings omni3;
  model::SingleIntegratorSettings single_integrator;
  /// Initial pose [m, m, rad].
  model::State initial = model::State::Zero();
  /// The place the initial pose was taken from, if given by name (else empty).
  std::string initial_place;

  /// A model built from the selected settings.
  [[nodiscard]] std::unique_ptr<model::RobotModel> make_model() const;
};

/// `user:` section: the guided person.
struct UserSpec {
  sim::FollowerState initial;  ///< position [m] and heading [rad]; velocity and noise 0
  sim::FollowerSettings follower;
  sim::DetectionSettings detection;
};

/// One `pedestrians.tracks` entry: a track file and how it is placed.
struct TrackSource {
  std::filesystem::path file;  ///< resolved against the scenario file's directory
  TrackFileSettings settings;
  int num_pedestrians = 0;  ///< tracks it contributed to the crowd
};

/// Where the specification text came from (`specification:`).
enum class SpecificationOrigin { kNone, kInline, kFile };

struct SpecificationSpec {
  SpecificationOrigin origin = SpecificationOrigin::kNone;
  std::string text;            ///< the specification source (empty when kNone)
  std::filesystem::path file;  ///< resolved path when kFile
  /// The parsed specification (against Scenario::vocabulary); an empty formula (true) when
  /// kNone.
  stl::Specification parsed;
};

struct Scenario {
  std::string name;         ///< `name:`, default the file stem
  std::string description;  ///< `description:`
  Expectation expect;       ///< `expect:` (not inherited through extends)
  /// The file it was loaded from (empty for load_scenario_text).
  std::filesystem::path source;

  sim::World world;
  RobotSpec robot;
  UserSpec user;
  /// The pedestrians, scripted first then replayed tracks (sim::Crowd keeps both lists).
  sim::Crowd crowd;
  std::vector<TrackSource> track_sources;
  /// `pedestrians.model`, `.social_force`, `.reactive_replay`: how the crowd moves.
  sim::CrowdMotionSettings crowd_motion;

  SpecificationSpec specification;
  /// Places (with heading) and regions of the world, plus the entities robot and user.
  stl::Vocabulary vocabulary;

  control::ControllerSettings controller;
  ObstacleMode obstacle_mode = ObstacleMode::kSeparate;
  /// `specification.barrier:`: how the specification is compiled into B(x, t). Its max_speed
  /// is the speed the robot can reach (controller.max_speed, or the wheels' limit when lower),
  /// never a key of its own.
  stl::BarrierSettings barrier;

  sim::RunnerSettings runner;  ///< `sim:` section (period T, duration, seed, ...)

  /// `metrics.guiding`: the interval of the in-view ratio (default: detection to the end).
  GuidingPhase guiding;

  /// What the loader found valid but probably not meant, one line each
  /// `FILE:LINE:COL: FIELD.PATH = VALUE: message` (docs/scenario.md, "Warnings"); `cbfstl
  /// validate` and `cbfstl run` print them.
  std::vector<std::string> warnings;

  /// The runner's initial conditions (robot pose, user state).
  [[nodiscard]] sim::RunnerInitial initial() const;
};

/// Loads a scenario file. Relative paths in it (specification file, track files) are relative
/// to the file's directory. Throws cbfstl::Error
/// `FILE:LINE:COL: FIELD.PATH = VALUE: message`, e.g.
/// `reference.yaml:12:14: controller.max_speed = -1: must be a finite number > 0`, or for an
/// unknown key `reference.yaml:3:5: controller.max_sped: unknown key (did you mean
/// 'max_speed'?)`.
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& path);

/// Loads a scenario from text; `name_for_errors` stands for the file name in messages and
/// relative paths resolve against `base_directory` (empty = the current directory).
[[nodiscard]] Scenario load_scenario_text(std::string_view yaml, std::string_view name_for_errors,
                                          const std::filesystem::path& base_directory = {});

/// Parses an angle written in a scenario: a number is radians; a string is a number followed
/// by a unit, `deg` or `rad` (`90 deg`, `1.5708 rad`, `-45deg`). Returns false if `text` is
/// neither.
[[nodiscard]] bool parse_angle(std::string_view text, double& radians);

}  // namespace cbfstl::io
