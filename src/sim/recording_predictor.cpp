#include "cbfstl/sim/recording_predictor.hpp"

namespace cbfstl::sim {

void RecordingPredictor::predict(const cbf::Person& person, double t, double step,
                                 std::span<Eigen::Vector2d> out) const noexcept {
  const bool known = person.id >= 0 && person.id < crowd_.size();
  Eigen::Vector2d last = person.position;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double ahead = static_cast<double>(k + 1) * step;
    if (!known) {
      out[k] = person.position + ahead * person.velocity;
      continue;
    }
    const PedestrianSample sample = crowd_.member(static_cast<std::size_t>(person.id), t + ahead);
    if (sample.present) last = sample.person.position;
    out[k] = last;
  }
}

}  // namespace cbfstl::sim
