#pragma once
/// \file
/// Whether the guided user is in the robot's view at one instant, and if not why: the one
/// definition the metrics, the events, the report and the video all use.
///
/// In view = inside the FOV sector (both sector rows h1, h2 >= 0, the signed distances to the
/// sector's edges of cbf::FieldOfView, as recorded in TraceRecord::fov_h1/h2 and trace.csv's
/// fov.h1/h2) and, when the FOV constraint has a distance band, at a distance within
/// [min_distance, max_distance].

#include <limits>
#include <string_view>

#include "cbfstl/cbf/field_of_view.hpp"

namespace cbfstl::sim {

/// The user's view state. When several reasons hold, the distance is named first: a user too
/// close stands beside or at the robot, where the sector's edges meet and the sector test says
/// little about the guiding, and a user too far has dropped behind whatever the bearing.
enum class UserView {
  kInView,         ///< inside the sector and the distance band
  kTooClose,       ///< nearer than the band's min_distance
  kTooFar,         ///< beyond the band's max_distance
  kOutsideSector,  ///< within the band but outside the sector (also: h1 or h2 NaN, no row)
};

/// The distance band of the view [m]; the default (0, +inf) means "no band".
struct ViewBand {
  double min_distance = 0.0;
  double max_distance = std::numeric_limits<double>::infinity();
};

/// The band of a FOV constraint: [min_distance, max_distance] when it has a distance band
/// (cbf::FieldOfViewSettings::distance_band), none otherwise. The run and a reader of an old run
/// directory both take the band from here.
[[nodiscard]] inline ViewBand view_band(bool distance_band, double min_distance,
                                        double max_distance) noexcept {
  return distance_band ? ViewBand{min_distance, max_distance} : ViewBand{};
}

/// The same for FOV settings.
[[nodiscard]] inline ViewBand view_band(const cbf::FieldOfViewSettings& fov) noexcept {
  return view_band(fov.distance_band, fov.min_distance, fov.max_distance);
}

/// Classifies one instant from the sector rows h1, h2 [m] and the robot-centre-to-user
/// distance [m]. A NaN distance is treated as within the band.
[[nodiscard]] UserView user_view(double h1, double h2, double distance,
                                 const ViewBand& band = {}) noexcept;

/// user_view(...) == UserView::kInView.
[[nodiscard]] inline bool user_in_view(double h1, double h2, double distance,
                                       const ViewBand& band = {}) noexcept {
  return user_view(h1, h2, distance, band) == UserView::kInView;
}

/// "in_view", "too_close", "too_far", "outside_sector" (the summary.json keys).
[[nodiscard]] std::string_view to_string(UserView view) noexcept;

}  // namespace cbfstl::sim
