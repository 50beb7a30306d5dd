// The only file of particles/ to edit when a gas-particle transfer correlation is added (the
// correlation itself goes into common, kiln/correlations/heat_transfer.hpp: docs/developing.md,
// "Adding a heat-transfer correlation").
#include "heat/transfer_correlation.hpp"
#include "kiln/correlations/heat_transfer.hpp"

namespace kiln::particles {

namespace {

class RanzMarshall final : public TransferCorrelation {
 public:
  explicit RanzMarshall(const Params&) {}
  [[nodiscard]] double number(double re, double pr, double) const override {
    return heat_transfer::ranz_marshall_number(re, pr);
  }
};

class LiMason final : public TransferCorrelation {
 public:
  explicit LiMason(const Params& p) : exponent_(p.number_or("voidage_exponent", 3.5, Range::closed(0.0, 10.0))) {}
  [[nodiscard]] double number(double re, double pr, double eps) const override {
    return heat_transfer::li_mason_number(re, pr, eps, exponent_);
  }

 private:
  double exponent_;
};

class Gunn final : public TransferCorrelation {
 public:
  explicit Gunn(const Params&) {}
  [[nodiscard]] double number(double re, double pr, double eps) const override {
    return heat_transfer::gunn_number(re, pr, eps);
  }
};

constexpr ModelEntry<TransferCorrelation> correlations[] = {
    {"ranz_marshall", "Ranz & Marshall 1952; Li-Mason 2002 eq. 9 (heat) and eq. 32 (mass)", "",
     "model = \"ranz_marshall\"", make<RanzMarshall, TransferCorrelation>},
    {"li_mason", "Li & Mason 2002, Drying Technology 20, eqs. 12-14 (three Re branches, voidage exponent)",
     "voidage_exponent [-] (3.5): exponent n of eps^n", "model = \"li_mason\"\nvoidage_exponent = 3.5",
     make<LiMason, TransferCorrelation>},
    {"gunn", "Gunn 1978, Int. J. Heat Mass Transfer 21, 467, eq. 21 (beds, 0.35 <= eps <= 1)", "",
     "model = \"gunn\"", make<Gunn, TransferCorrelation>},
};

}  // namespace

std::span<const ModelEntry<TransferCorrelation>> transfer_correlations() { return correlations; }

}  // namespace kiln::particles
