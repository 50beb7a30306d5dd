#pragma once
#include "heat/transfer_correlation.hpp"

namespace kiln::particles {

/// Ranz & Marshall (1952), Chem. Eng. Prog. 48: Nu = 2 + 0.6 Re^1/2 Pr^1/3 (Li-Mason eq. 9 and,
/// with Sc, eq. 32). Measured on evaporating drops, Re < 200; Nu -> 2 (conduction) as Re -> 0.
double ranz_marshall_number(double reynolds, double prandtl_or_schmidt);

class RanzMarshall final : public TransferCorrelation {
 public:
  explicit RanzMarshall(const Params&) {}
  [[nodiscard]] double number(double re, double pr, double) const override { return ranz_marshall_number(re, pr); }
};

}  // namespace kiln::particles
