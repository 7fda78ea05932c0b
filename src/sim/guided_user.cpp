#include "cbfstl/sim/guided_user.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "cbfstl/sim/user_view.hpp"
#include "sim/record_time.hpp"

namespace cbfstl::sim {

GuidedUserMetrics compute_guided_user(std::span<const TraceRecord> trace,
                                      const MetricsSettings& settings) {
  GuidedUserMetrics m;
  std::vector<double> distances;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const TraceRecord& r = trace[k];
    if (!(r.time >= settings.view_from && r.time <= settings.view_to)) continue;
    ++m.phase_steps;
    if (!std::isnan(r.user_distance)) distances.push_back(r.user_distance);
    const double duration = internal::record_duration(trace, k);
    switch (r.user_view) {
      case UserView::kInView:
        ++m.in_view_steps;
        continue;
      case UserView::kTooClose:
        m.too_close_time += duration;
        break;
      case UserView::kTooFar:
        m.too_far_time += duration;
        break;
      case UserView::kOutsideSector:
        m.outside_sector_time += duration;
        break;
    }
    m.out_of_view_time += duration;
  }
  if (!distances.empty()) {
    double sum = 0.0;
    for (const double d : distances) sum += d;
    m.distance_mean = sum / static_cast<double>(distances.size());
    std::sort(distances.begin(), distances.end());
    m.distance_min = distances.front();
    m.distance_max = distances.back();
    m.distance_p90 = internal::nearest_rank(distances, 0.90);
  }
  return m;
}

}  // namespace cbfstl::sim
