#pragma once
#include "heat/transfer_correlation.hpp"

namespace kiln::particles {

/// Li & Mason (2002), Drying Technology 20(2) 255, eqs. 12-14 (li-mason-2002-dem-air-drying.txt):
/// Ranz-Marshall modified for high Re and for neighbouring particles through eps^n:
///   Re <= 200:        Nu = 2 + 0.6 eps^n Re^1/2 Pr^1/3
///   200 < Re <= 1500: Nu = 2 + 0.5 eps^n Re^1/2 Pr^1/3 + 0.02 eps^n Re^0.8 Pr^1/3
///   Re > 1500:        Nu = 2 + 4.5e-5 eps^n Re^1.8
/// Fitted on 3 mm polyethylene pellets with n = 3.5 (dilute pneumatic conveying).
double li_mason_number(double reynolds, double prandtl_or_schmidt, double porosity, double voidage_exponent);

class LiMason final : public TransferCorrelation {
 public:
  explicit LiMason(const Params& p);
  [[nodiscard]] double number(double re, double pr, double eps) const override {
    return li_mason_number(re, pr, eps, exponent_);
  }

 private:
  double exponent_;
};

}  // namespace kiln::particles
