#pragma once
// gas_gap: conduction through the gas between neighbouring particles and between a particle and a
// wall, for pairs that touch and for pairs that are close but apart (particle-fluid-particle
// conduction). docs/dem.md, "Gas-gap conduction", gives the derivation and the references.
//
// The gas lens is that of Rong & Horio (1999; as in MFIX-DEM's des_thermo_cond): a sphere of radius
// (1 + lens_ratio) R around the larger particle; heat crosses the gas where this lens meets the other
// surface, a disc of radius r_o about the line of centres, along paths parallel to that line. With
// the surfaces near the axis as paraboloids (gap h + r^2 / (2 R*), R* = R_i R_j / (R_i + R_j); a
// plane wall: R* = R) the lens integral has the closed form
//     G_gas = k_g \int_0^{r_o} 2 pi r dr / (g_0 + r^2 / (2 R*)) = 2 pi R* k_g ln(1 + r_o^2 / (2 R* g_0)),
//     g_0 = max(h, s) + 2 R* / kappa^2,  kappa = k_s / k_g,
// where h >= 0 is the surface gap (an overlap of the soft DEM counts as touching, h = 0), s the
// minimum gap (min_gap_m) and 2 R* / kappa^2 the solid's own resistance near the contact: Batchelor
// & O'Brien (1977) show that for kappa >> 1 the heat through two touching spheres is limited by the
// solid within r ~ R* / kappa of the axis, and that their conductance goes from 2 pi R* k_g ln(kappa^2)
// at contact (lambda = kappa^2 h / (2 R*) << 1) to the gas-only 2 pi R* k_g ln(1 + r_o^2 / (2 R* h))
// at gaps with lambda >> 1: g_0 reproduces both limits in one formula. The pair is counted while the
// lens reaches the other surface: surface gap below lens_ratio times the larger radius (the cut-off).
#include <memory>
#include <optional>

#include "contact_heat/conduction.hpp"
#include "contact_heat/contact_heat_model.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles::contact_heat {

/// Square of the radius [m^2] of the disc where the lens of radius (1 + lens_ratio) * max(r1, r2)
/// around the larger sphere meets the smaller one, centres d apart; 0 when it does not reach it.
double lens_disc_radius2(double r1, double r2, double d, double lens_ratio);
/// The same against a plane at centre distance `distance` from a sphere of radius r.
double lens_disc_radius2_wall(double r, double distance, double lens_ratio);
/// The closed form above: conductance [W/K] of the gas lens of disc radius^2 `ro2` between
/// paraboloid surfaces of effective radius `r_eff` at surface gap `gap` (negative: touching).
double gas_gap_conductance(double r_eff, double gap, double ro2, double k_gas, double k_solid, double min_gap);

/// Gas conductivity of a pair [W/(m K)]: a constant from the scene, or dry air at the mean
/// temperature of the two surfaces (stagnant gas in the gap takes the solids' temperature).
struct GasConductivity {
  std::optional<double> constant_W_per_mK;
  [[nodiscard]] double at(double t1_K, double t2_K) const;
};

class GasGap final : public ContactHeatModel {
 public:
  explicit GasGap(const Params& p);
  void configure(const HeatMaterial& m) override;
  [[nodiscard]] bool needs_normal_force() const override { return solid_ != nullptr; }
  [[nodiscard]] double pair_reach_m(double max_radius_m) const override { return lens_ratio_ * max_radius_m; }
  void pair_heat(const HeatContacts& c, HeatRates& out) const override;
  void wall_heat(const HeatContacts& c, HeatRates& out) const override;
  [[nodiscard]] bool static_positions_allowed() const override { return solid_ == nullptr; }

 private:
  GasConductivity gas_;
  double lens_ratio_ = 0.05;
  double min_gap_m_ = 0.0;
  std::unique_ptr<Chaudhuri> solid_;  // solid_contact = "chaudhuri": direct conduction added
};

}  // namespace kiln::particles::contact_heat
