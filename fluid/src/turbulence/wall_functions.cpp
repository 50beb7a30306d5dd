#include "turbulence/wall_functions.hpp"

#include <algorithm>

namespace kiln::fluid::wall_functions {

double laminar_limit() {
  static const double limit = [] {
    double y = 11.0;
    for (int i = 0; i < 50; ++i) y = std::log(E * y) / kappa;  // a contraction: converges to 11.2250...
    return y;
  }();
  return limit;
}

WallCell log_law_cell(double rho, double mu, double k, double y_p, double speed, double c_mu) {
  WallCell w;
  const double u_star = std::pow(c_mu, 0.25) * std::sqrt(std::max(k, 0.0));
  w.y_star = rho * u_star * y_p / mu;
  w.epsilon_m2_s3 = u_star * u_star * u_star / (kappa * y_p);
  if (w.y_star <= laminar_limit()) {
    w.mu_wall_Pa_s = mu;  // viscous sublayer: tau_w = mu U_P / y_p, no production
    return w;
  }
  w.mu_wall_Pa_s = mu * w.y_star * kappa / std::log(E * w.y_star);
  const double tau_w = w.mu_wall_Pa_s * speed / y_p;
  w.production_W_m3 = tau_w * tau_w / (kappa * rho * u_star * y_p);  // tau_w dU/dy of the log law
  return w;
}

}  // namespace kiln::fluid::wall_functions
