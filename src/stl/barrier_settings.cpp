#include "cbfstl/stl/barrier_settings.hpp"

#include <cmath>
#include <string>

#include "common/setting_check.hpp"

namespace cbfstl::stl {

void BarrierSettings::validate() const {
  const cbfstl::internal::SettingCheck check("barrier");
  check.positive("eta", eta);
  check.positive("margin", margin);
  check.positive("delta", delta);
  check.require(gamma_inf_fraction > 0.0 && gamma_inf_fraction < 1.0, "gamma_inf_fraction",
                gamma_inf_fraction, "must be in (0, 1)");
  check.require(kappa > 0.0 && kappa <= 1.0, "kappa", kappa, "must be in (0, 1]");
  check.positive("max_speed", max_speed);
  check.require(std::isfinite(unbounded_rho_opt) && unbounded_rho_opt > margin, "unbounded_rho_opt",
                unbounded_rho_opt, "must be finite and > margin");
}

}  // namespace cbfstl::stl
