#pragma once
/// \file
/// The guided user during the guiding phase [MetricsSettings::view_from, view_to]: how often
/// and how long it was in view (TraceRecord::user_view, as the runner recorded it), why not
/// when it was not, and how far it kept
/// from the robot. Contacts with the user are in ContactMetrics (user).

#include <limits>
#include <span>

#include "cbfstl/sim/metrics_settings.hpp"
#include "cbfstl/sim/trace.hpp"

namespace cbfstl::sim {

struct GuidedUserMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int phase_steps = 0;    ///< records in the phase
  int in_view_steps = 0;  ///< of which with the user in view
  /// Durations (internal::record_duration) of the phase's records with the user out of view
  /// [s]: in total and per reason (UserView); total = too_close + too_far + outside_sector.
  double out_of_view_time = 0.0;
  double too_close_time = 0.0;
  double too_far_time = 0.0;
  double outside_sector_time = 0.0;
  /// The robot-centre-to-user distance over the phase's records [m]: smallest, mean (per
  /// record), largest and nearest-rank 90th percentile; NaN when the phase has no record.
  double distance_min = kNaN;
  double distance_mean = kNaN;
  double distance_max = kNaN;
  double distance_p90 = kNaN;

  /// in_view_steps / phase_steps (NaN: no record in the phase).
  [[nodiscard]] double in_view_ratio() const noexcept {
    return phase_steps > 0 ? static_cast<double>(in_view_steps) / phase_steps : kNaN;
  }
};

[[nodiscard]] GuidedUserMetrics compute_guided_user(std::span<const TraceRecord> trace,
                                                    const MetricsSettings& settings);

}  // namespace cbfstl::sim
