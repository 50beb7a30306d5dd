#pragma once
#include "heat/transfer_correlation.hpp"

namespace kiln::particles {

/// Gunn (1978), Int. J. Heat Mass Transfer 21, 467, eq. 21, for fixed and fluidised beds
/// (0.35 <= eps <= 1, Re up to 1e5):
///   Nu = (7 - 10 eps + 5 eps^2)(1 + 0.7 Re_s^0.2 Pr^1/3) + (1.33 - 2.4 eps + 1.2 eps^2) Re_s^0.7 Pr^1/3
/// where Gunn's Re_s uses the superficial slip velocity, Re_s = eps * Re (interstitial). At eps = 1
/// and Re = 0 it gives Nu = 2.
double gunn_number(double interstitial_reynolds, double prandtl_or_schmidt, double porosity);

class Gunn final : public TransferCorrelation {
 public:
  explicit Gunn(const Params&) {}
  [[nodiscard]] double number(double re, double pr, double eps) const override { return gunn_number(re, pr, eps); }
};

}  // namespace kiln::particles
