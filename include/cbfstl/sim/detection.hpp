#pragma once
/// \file
/// Detection of the user (method.md section 7): the robot waits until the user comes within
/// detection range and, optionally, inside a sensor sector; that instant starts the
/// specification clock (the paper's ChargePose -> HomePose trigger). The detection is latched:
/// it happens once and is never undone.

#include <Eigen/Core>
#include <numbers>
#include <optional>

#include "cbfstl/model/robot_model.hpp"

namespace cbfstl::sim {

struct DetectionSettings {
  /// Detection range: the user is detectable within this distance of the robot centre [m],
  /// > 0.
  double range = 3.0;
  /// Also require the user inside the sensor sector below (e.g. a forward camera).
  bool use_sector = false;
  /// Sensor sector width [rad], in (0, 2 pi]; 2 pi = all around.
  double sector_width = 2.0 * std::numbers::pi / 3.0;
  /// Sensor sector centre bearing in the robot frame [rad]; 0 = straight ahead.
  double sector_bearing = 0.0;
  /// Throws cbfstl::Error naming the field and the value.
  void validate() const;
};

class Detector {
 public:
  /// Validates the settings (throws cbfstl::Error).
  explicit Detector(const DetectionSettings& settings = {});

  /// True iff the user at `user` [m] is detectable from the robot pose `robot` right now.
  [[nodiscard]] bool detectable(const model::State& robot,
                                const Eigen::Vector2d& user) const noexcept;
  /// Checks at time t [s]; returns t the first time the user is detectable, nothing before
  /// and nothing ever after (latched).
  std::optional<double> update(double t, const model::State& robot,
                               const Eigen::Vector2d& user) noexcept;
  /// The detection time, once detected.
  [[nodiscard]] std::optional<double> detection_time() const noexcept { return time_; }
  [[nodiscard]] bool detected() const noexcept { return time_.has_value(); }
  /// Forgets the detection (for a new run).
  void reset() noexcept { time_.reset(); }
  [[nodiscard]] const DetectionSettings& settings() const noexcept { return settings_; }

 private:
  DetectionSettings settings_;
  std::optional<double> time_;
};

}  // namespace cbfstl::sim
