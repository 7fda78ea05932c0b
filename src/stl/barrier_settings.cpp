#include "cbfstl/stl/barrier_settings.hpp"

#include <cmath>
#include <string>

#include "cbfstl/error.hpp"
#include "stl/number_format.hpp"
#include "stl/text.hpp"

namespace cbfstl::stl {

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    throw Error(internal::concat(
        {"barrier.", field, " = ", internal::format_number(value, false), ": ", rule}));
  }
}

}  // namespace

void BarrierSettings::validate() const {
  require(std::isfinite(eta) && eta > 0.0, "eta", eta, "must be > 0");
  require(std::isfinite(margin) && margin > 0.0, "margin", margin, "must be > 0");
  require(std::isfinite(delta) && delta > 0.0, "delta", delta, "must be > 0");
  require(gamma_inf_fraction > 0.0 && gamma_inf_fraction < 1.0, "gamma_inf_fraction",
          gamma_inf_fraction, "must be in (0, 1)");
  require(kappa > 0.0 && kappa <= 1.0, "kappa", kappa, "must be in (0, 1]");
  require(std::isfinite(max_speed) && max_speed > 0.0, "max_speed", max_speed, "must be > 0");
  require(std::isfinite(unbounded_rho_opt) && unbounded_rho_opt > margin, "unbounded_rho_opt",
          unbounded_rho_opt, "must be finite and > margin");
}

}  // namespace cbfstl::stl
