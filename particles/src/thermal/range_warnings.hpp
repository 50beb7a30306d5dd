#pragma once
// Where a run leaves the range of the particle models, said once per run and cause (issue 13,
// item 10), naming the particle, the time and the value:
//  - liquid water below 273.15 K, in a particle or in the gas around a wet particle: kiln has no ice
//    model, so the water stays liquid (supercooled) and evaporates as liquid water would;
//  - water beyond what the pores hold (condensation from a gas above saturation at the surface):
//    the excess is a surface film on a particle of unchanged diameter, which evaporates first (a wet
//    surface dries at the constant rate whatever the drying model, until the critical moisture).
#include <cstddef>
#include <functional>
#include <span>

#include "thermal/material.hpp"

namespace kiln::particles {

/// What the checks read of the particles after a window (empty spans for what the scene has not).
struct ParticleView {
  std::span<const double> temperature_K, moisture_kg, diameter_m, dry_mass_kg;
  std::span<const double> gas_temperature_K;      // of the window (empty without gas)
  std::function<bool(std::size_t)> evaporated;    // a droplet that is gone
};

class RangeWarnings {
 public:
  explicit RangeWarnings(const Material& material) : material_(material) {}
  /// Warns (spdlog) about the first particle out of range at t for each cause not warned yet.
  void check(const ParticleView& particles, double t_s);

 private:
  void check_frozen(const ParticleView& p, double t_s);
  void check_pores(const ParticleView& p, double t_s);
  const Material& material_;
  bool cold_particle_ = false, cold_gas_ = false, beyond_pores_ = false;
};

/// Water [kg] the pores of a particle of diameter d hold (porosity x volume x rho_l(293.15 K)):
/// what insertion allows at most.
double pore_water_kg(const Material& material, double diameter_m);

}  // namespace kiln::particles
