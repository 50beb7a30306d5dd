#include "thermal/thermal_batch.hpp"

#include <algorithm>
#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::particles {

namespace {
constexpr double T_ref = constants::enthalpy_reference_temperature;
constexpr double c_liquid = water::liquid_heat_capacity;
// Below this fraction of its moisture scale a particle counts as dry: the rest evaporates at once
// (a receding core's rate ~ m^(1/3) would otherwise need ever smaller steps to reach zero).
constexpr double dry_fraction = 1e-9;
// A pure droplet's heat capacity is its water's: T = T_ref + H / (m c_l). H is held to an absolute
// tolerance of rtol x (initial water x c_l x 1 K), so at m = f x initial water the temperature is
// only known to about rtol / f kelvin, and below f ~ rtol it is noise (the 49.2 um droplet of
// issue 13 reached -1217 K, then NaN, before its dry-out was located). A droplet therefore counts as
// evaporated at f = 100 rtol (temperature still to 0.01 K); its last water leaves at once, which
// shortens its d^2-law lifetime by f^(2/3) (2e-3 at the default rtol 1e-6, 5e-6 at rtol 1e-9).
constexpr double droplet_resolution = 100.0;
// Accumulators feed no derivative: they take no part in error control.
constexpr double accumulator_atol = 1e300;
// Dry flags: 0 wet, 1 dry (no water left), 2 dried out inside this window, last drop still to go.
constexpr std::uint8_t wet = 0, dry = 1, drying_out = 2;
}  // namespace

double temperature_from_enthalpy(double H, double dry_mass, double moisture, double solid_cp) {
  const double capacity = dry_mass * solid_cp + std::max(moisture, 0.0) * c_liquid;
  return capacity > 0 ? T_ref + H / capacity : T_ref;
}

double enthalpy_at(double T, double dry_mass, double moisture, double solid_cp) {
  return (dry_mass * solid_cp + moisture * c_liquid) * (T - T_ref);
}

double droplet_diameter(double liquid_mass) {
  const double rho = water::saturated_liquid_density(293.15);
  return std::cbrt(6.0 * std::max(liquid_mass, 0.0) / (constants::pi * rho));
}

ThermalBatch::ThermalBatch(const ThermalModels& models, const ParticleConstants& constants,
                           const WindowConstants& window, std::span<std::uint8_t> dry_flags, std::size_t first,
                           std::size_t count, double rtol)
    : models_(models),
      constants_(constants),
      window_(window),
      dry_(dry_flags),
      first_(first),
      count_(count),
      layout_{models.drying != nullptr},
      rtol_(rtol),
      rates_(count),
      points_(layout_.drying ? count : 0),
      evaporation_(layout_.drying ? count : 0),
      temperature_(count) {}

double ThermalBatch::heat_capacity_of_solids(std::size_t) const { return models_.material.solid_heat_capacity_J_per_kgK; }

double ThermalBatch::dry_threshold_kg(std::size_t p) const {
  const double fraction = models_.material.is_droplet() ? std::max(dry_fraction, droplet_resolution * rtol_) : dry_fraction;
  return fraction * constants_.moisture_scale_kg[first_ + p];
}

void ThermalBatch::rates(std::size_t begin, std::size_t n, std::span<const double> y, std::span<Rates> out) {
  const std::size_t s = layout_.states();
  const bool droplets = models_.material.is_droplet();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t g = first_ + begin + k;
    const double m = layout_.drying ? y[k * s + StateLayout::moisture] : 0.0;
    temperature_[k] = temperature_from_enthalpy(y[k * s], constants_.dry_mass_kg[g], m, heat_capacity_of_solids(g));
    double hA = window_.heat_conductance_W_per_K[g];
    if (droplets) {
      // A droplet's diameter follows its mass inside the window: rebuild hA and G_f from d.
      const double d = droplet_diameter(m);
      const double re = window_.reynolds_per_m[g] * d;
      hA = models_.heat_transfer
               ? constants::pi * d * window_.gas_conductivity[g] *
                     models_.heat_transfer->number(re, window_.prandtl[g], window_.porosity[g])
               : 0.0;
      points_[k].diameter_m = d;
      points_[k].film_conductance_kg_per_s = evaporation::film_conductance(
          d, models_.mass_transfer->number(re, window_.schmidt[g], window_.porosity[g]),
          window_.vapour_diffusivity_m2_per_s[g], window_.pressure_Pa[g], window_.film_temperature_K[g]);
    } else if (layout_.drying) {
      points_[k].diameter_m = constants_.diameter_m[g];
      points_[k].film_conductance_kg_per_s = window_.film_conductance_kg_per_s[g];
    }
    out[k].heat_from_gas_W = hA * (window_.gas_temperature_K[g] - temperature_[k]);
    if (layout_.drying) {
      auto& p = points_[k];
      p.temperature_K = temperature_[k];
      p.moisture_kg = m;
      p.critical_moisture_kg = constants_.critical_moisture_kg[g];
      p.pressure_Pa = window_.pressure_Pa[g];
      p.log_gas_air_pressure = window_.log_gas_air_pressure[g];
      p.vapour_diffusivity_m2_per_s = window_.vapour_diffusivity_m2_per_s[g];
      p.dry = dry_[g] != 0;
    }
  }
  if (!layout_.drying) return;
  models_.drying->evaporation_rates(std::span(points_).first(n), std::span(evaporation_).first(n));
  for (std::size_t k = 0; k < n; ++k) {
    out[k].evaporation_kg_per_s = evaporation_[k];
    out[k].vapour_enthalpy_J_per_kg = c_liquid * (temperature_[k] - T_ref) + water::latent_heat_tabulated(temperature_[k]);
  }
}

void ThermalBatch::assemble(std::size_t begin, std::span<const Rates> r, std::span<double> ydot) const {
  const std::size_t s = layout_.states();
  for (std::size_t k = 0; k < r.size(); ++k) {
    const std::size_t g = first_ + begin + k;
    double* d = ydot.data() + k * s;
    const double vapour_power = r[k].evaporation_kg_per_s * r[k].vapour_enthalpy_J_per_kg;
    d[StateLayout::enthalpy] = r[k].heat_from_gas_W + window_.external_heat_W[g] - vapour_power;
    d[layout_.heat_from_gas()] = r[k].heat_from_gas_W;
    if (layout_.drying) {
      d[StateLayout::moisture] = -r[k].evaporation_kg_per_s;
      d[layout_.vapour_enthalpy()] = vapour_power;
    }
  }
}

void ThermalBatch::derivatives(std::span<const double> y, std::span<double> ydot) {
  rates(0, count_, y, rates_);
  assemble(0, rates_, ydot);
}

void ThermalBatch::limited_derivatives(std::span<const double> y, std::span<const double> y_start, double h,
                                       std::span<double> ydot) {
  rates(0, count_, y, rates_);
  if (layout_.drying) {
    const std::size_t s = layout_.states();
    for (std::size_t k = 0; k < count_; ++k) {
      const double available = std::max(y_start[k * s + StateLayout::moisture], 0.0);
      rates_[k].evaporation_kg_per_s = std::min(rates_[k].evaporation_kg_per_s, available / h);
    }
  }
  assemble(0, rates_, ydot);
}

void ThermalBatch::jacobian_block(std::size_t p, std::span<const double> y, std::span<double> jac) {
  const std::size_t s = layout_.states(), d = layout_.dynamic();
  double base[4], shifted[4], ydot0[4], ydot1[4];
  std::copy(y.begin(), y.end(), base);
  Rates r;
  rates(p, 1, {base, s}, {&r, 1});
  assemble(p, {&r, 1}, {ydot0, s});
  const std::size_t g = first_ + p;
  const double capacity = constants_.dry_mass_kg[g] * heat_capacity_of_solids(g) +
                          (layout_.drying ? std::max(base[1], 0.0) : 0.0) * c_liquid;
  for (std::size_t c = 0; c < d; ++c) {
    std::copy(base, base + s, shifted);
    // Forward differences: a 1e-3 K enthalpy step, a 1e-7 relative moisture step (never below 0).
    const double step = c == 0 ? std::max(capacity * 1e-3, 1e-30)
                               : std::max(1e-7 * std::max(base[1], 0.0), 1e-9 * constants_.moisture_scale_kg[g]);
    shifted[c] += step;
    rates(p, 1, {shifted, s}, {&r, 1});
    assemble(p, {&r, 1}, {ydot1, s});
    for (std::size_t row = 0; row < s; ++row) jac[row * d + c] = (ydot1[row] - ydot0[row]) / step;
  }
}

std::size_t ThermalBatch::roots_per_particle() const {
  if (!layout_.drying) return 0;
  return models_.drying->has_falling_rate() ? 2 : 1;
}

void ThermalBatch::roots(std::span<const double> y, std::span<double> g) {
  const std::size_t s = layout_.states(), per = roots_per_particle();
  for (std::size_t k = 0; k < count_; ++k) {
    const double m = y[k * s + StateLayout::moisture];
    g[k * per] = m - dry_threshold_kg(k);
    if (per == 2) g[k * per + 1] = m - constants_.critical_moisture_kg[first_ + k];
  }
}

void ThermalBatch::snap_dry(std::size_t p, std::span<double> y) const {
  const double m = y[StateLayout::moisture];
  const std::size_t g = first_ + p;
  if (m <= 0.0) {
    y[StateLayout::moisture] = 0.0;
    dry_[g] = dry;
    return;
  }
  const double T = temperature_from_enthalpy(y[0], constants_.dry_mass_kg[g], m, heat_capacity_of_solids(g));
  // The last drop leaves with its vapour enthalpy; a droplet without solids leaves nothing behind.
  const double carried = constants_.dry_mass_kg[g] > 0
                             ? m * (c_liquid * (T - T_ref) + water::latent_heat_tabulated(T))
                             : y[StateLayout::enthalpy];
  y[StateLayout::enthalpy] -= carried;
  y[layout_.vapour_enthalpy()] += carried;
  y[StateLayout::moisture] = 0.0;
  dry_[g] = dry;
}

bool ThermalBatch::on_root(std::size_t p, std::size_t which, int direction, double time_left_s,
                           std::span<double> y) {
  const std::size_t g = first_ + p;
  if (which != 0) {  // the critical moisture: the crust starts (or the core refills); nothing jumps
    ++regime_switches_;
    return false;
  }
  if (direction > 0) {
    if (dry_[g] != wet) dry_[g] = wet;  // condensation wetted a dry particle; the rate is continuous there
    return false;
  }
  if (dry_[g] != wet) return false;
  // Dry-out: evaporation stops, a jump in the right-hand side. When the water that would still
  // have evaporated before the window's end is below the moisture tolerance, the jump is invisible
  // to the integrator: the last drop leaves at the window's end and one restart serves the whole
  // batch. Otherwise the particle dries now and the integrator restarts.
  Rates r;
  rates(p, 1, y, {&r, 1});
  const double tolerance_kg = rtol_ * constants_.moisture_scale_kg[g];
  if (std::abs(r.evaporation_kg_per_s) * time_left_s < tolerance_kg) {
    dry_[g] = drying_out;
    return false;
  }
  snap_dry(p, y);
  return true;
}

bool ThermalBatch::end_of_window(std::span<double> y) {
  if (!layout_.drying) return false;  // no dry flags without a drying model
  const std::size_t s = layout_.states();
  bool changed = false;
  for (std::size_t p = 0; p < count_; ++p) {
    if (dry_[first_ + p] != drying_out) continue;
    snap_dry(p, y.subspan(p * s, s));
    changed = true;
  }
  return changed;
}

bool ThermalBatch::after_step(std::size_t p, std::span<double> y) {
  if (!layout_.drying) return false;
  const double m = y[StateLayout::moisture];
  const std::size_t g = first_ + p;
  if (dry_[g] != dry && m < dry_threshold_kg(p)) {
    snap_dry(p, y);
    return true;
  }
  if (dry_[g] == dry && m > dry_threshold_kg(p)) dry_[g] = wet;
  return false;
}

void ThermalBatch::absolute_tolerances(std::span<double> atol) const {
  const std::size_t s = layout_.states();
  for (std::size_t k = 0; k < count_; ++k) {
    const std::size_t g = first_ + k;
    double* a = atol.data() + k * s;
    // Absolute tolerances scaled like the states: rtol x (heat capacity x 1 K) and rtol x moisture scale.
    const double capacity = constants_.dry_mass_kg[g] * heat_capacity_of_solids(g) +
                            (layout_.drying ? constants_.moisture_scale_kg[g] * c_liquid : 0.0);
    a[StateLayout::enthalpy] = rtol_ * capacity;
    a[layout_.heat_from_gas()] = accumulator_atol;
    if (layout_.drying) {
      a[StateLayout::moisture] = rtol_ * constants_.moisture_scale_kg[g];
      a[layout_.vapour_enthalpy()] = accumulator_atol;
    }
  }
}

void ThermalBatch::constraints(std::span<double> c) const {
  const std::size_t s = layout_.states();
  std::fill(c.begin(), c.end(), 0.0);
  if (!layout_.drying) return;
  for (std::size_t k = 0; k < count_; ++k) c[k * s + StateLayout::moisture] = 1.0;
}

}  // namespace kiln::particles
