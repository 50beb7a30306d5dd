#pragma once
// Conductive heat through particle-particle and particle-wall contacts ([contact_heat] model =
// "..."). A scene without [contact_heat] builds none and computes none of it.
//
// Every model adds the heat rate of each touching pair as +q to one particle and -q to the other,
// so what one gains the other loses exactly; heat from walls at a fixed temperature is booked per
// wall for the energy ledger.
#include <cmath>
#include <span>
#include <vector>

#include "core/force_context.hpp"
#include "walls/wall.hpp"

namespace kiln::particles::contact_heat {

/// Solid properties the conduction formulas need ([material] of the scene, moduli from [contact]).
struct HeatMaterial {
  double conductivity_W_per_mK = 0;
  double density_kg_per_m3 = 0;
  double heat_capacity_J_per_kgK = 0;
  double pair_modulus_Pa = 0;  // effective E* of two particles
  double wall_modulus_Pa = 0;  // effective E* of a particle and a wall
};

/// What a model reads in one heat pass: the particles, their pair and wall contacts, the walls'
/// thermal properties and the step [s].
struct HeatContacts {
  const dem::ParticleArrays& p;
  const dem::PairList& pairs;
  const dem::Domain& domain;
  const dem::WallList& walls;
  const std::vector<dem::WallContactPoint>& wall_geometry;
  std::span<const walls::WallThermal* const> wall_thermal;
  double dt;
  /// Gas temperature each particle sees [K] (slot order), when a coupled run knows it; empty
  /// otherwise (a model that needs the gas then takes the particles' temperatures).
  std::span<const double> gas_temperature_K;
};

/// Where a model adds its heat rates [W]: per particle slot, per wall, and the gross |q| sum.
struct HeatRates {
  std::vector<double>& heat_W;
  std::vector<double>& wall_W;
  double& gross_W;
};

/// q [W] flows into particle i from j (what one gains the other loses exactly).
inline void book_pair(HeatRates& out, std::size_t i, std::size_t j, double q) {
  out.heat_W[i] += q;
  out.heat_W[j] -= q;
  out.gross_W += std::abs(q);
}
/// q [W] flows from wall w into particle s.
inline void book_wall(HeatRates& out, std::size_t s, std::size_t w, double q) {
  out.heat_W[s] += q;
  out.wall_W[w] -= q;
  out.gross_W += std::abs(q);
}

class ContactHeatModel {
 public:
  virtual ~ContactHeatModel() = default;
  /// Called once after construction with the solid properties of the scene.
  virtual void configure(const HeatMaterial& m) { material_ = m; }
  /// True when the model needs the elastic normal force of each contact (Chaudhuri).
  [[nodiscard]] virtual bool needs_normal_force() const { return false; }
  /// Surface gap [m] up to which the model conducts between particles (and walls) that do not
  /// touch, for particles up to `max_radius_m`: the DEM lists pairs this much further apart.
  [[nodiscard]] virtual double pair_reach_m(double /*max_radius_m*/) const { return 0.0; }
  /// True when the model needs nothing but positions, radii and temperatures (no contact force),
  /// so that it can run on particles held at fixed positions.
  [[nodiscard]] virtual bool static_positions_allowed() const { return false; }
  /// Adds the heat rate [W] of every touching pair: +q to the owner slot, -q to the partner, and
  /// |q| to gross_W (what the contact-heat books' round-off scales with: pairs cancel in the sum).
  virtual void pair_heat(const HeatContacts& c, HeatRates& out) const = 0;
  /// Adds the heat rate [W] from walls that have a temperature into touching particles, subtracts
  /// it from wall_W (one entry per wall) and adds its magnitude to gross_W.
  virtual void wall_heat(const HeatContacts& c, HeatRates& out) const = 0;

 protected:
  HeatMaterial material_;
};

}  // namespace kiln::particles::contact_heat
