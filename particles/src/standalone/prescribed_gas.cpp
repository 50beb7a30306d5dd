#include "standalone/prescribed_gas.hpp"

#include <algorithm>

#include "kiln/properties/humid_air.hpp"

namespace kiln::particles {

namespace {

// Humidity is given either as relative humidity (0..1 at the row's temperature) or as the vapour
// mass fraction; relative humidity above 1 is allowed (supersaturated gas condenses on particles).
double vapour_fraction(const Params& p, double T, double pressure, double fallback) {
  const bool has_rh = p.has("relative_humidity"), has_y = p.has("vapour_mass_fraction");
  if (has_rh && has_y) p.fail("relative_humidity", "give relative_humidity or vapour_mass_fraction, not both");
  if (has_rh) return humid_air::vapour_mass_fraction_at(T, pressure, p.number("relative_humidity", Range::closed(0, 2)));
  if (has_y) return p.number("vapour_mass_fraction", Range::right_open(0.0, 1.0));
  return fallback;
}

GasSample read_gas(const Params& p, const GasSample& fallback) {
  GasSample g;
  g.temperature_K = p.number_or("temperature_K", fallback.temperature_K, Range::closed(200.0, 2000.0));
  g.pressure_Pa = p.number_or("pressure_Pa", fallback.pressure_Pa, Range::closed(1e3, 1e7));
  g.vapour_mass_fraction = vapour_fraction(p, g.temperature_K, g.pressure_Pa, fallback.vapour_mass_fraction);
  g.slip_speed_m_per_s = p.number_or("slip_speed_m_per_s", fallback.slip_speed_m_per_s, Range::closed(0.0, 1000.0));
  g.porosity = p.number_or("porosity", fallback.porosity, Range::left_open(0.0, 1.0));
  return g;
}

}  // namespace

PrescribedGas PrescribedGas::from_scene(const SceneFile& scene) {
  const auto table = scene.table("prescribed_gas");
  GasSample base;
  base.temperature_K = table.number("temperature_K", Range::closed(200.0, 2000.0));
  base = read_gas(table, base);
  PrescribedGas gas;
  gas.rows_.push_back({0.0, base});
  for (const auto& row : table.tables("schedule")) {
    const double t = row.number("time_s", Range::non_negative());
    if (t < gas.rows_.back().time_s) row.fail("time_s", "schedule rows must be in increasing time");
    const GasSample g = read_gas(row, gas.rows_.back().gas);
    if (t == 0.0) gas.rows_.front().gas = g; else gas.rows_.push_back({t, g});
    row.reject_unread_keys();
  }
  return gas;
}

GasSample PrescribedGas::at(double t) const {
  if (t <= rows_.front().time_s) return rows_.front().gas;
  if (t >= rows_.back().time_s) return rows_.back().gas;
  const auto next = std::ranges::upper_bound(rows_, t, {}, &Row::time_s);
  const auto prev = next - 1;
  const double w = (t - prev->time_s) / (next->time_s - prev->time_s);
  auto lerp = [w](double a, double b) { return a + w * (b - a); };
  const GasSample &a = prev->gas, &b = next->gas;
  return {lerp(a.temperature_K, b.temperature_K), lerp(a.pressure_Pa, b.pressure_Pa),
          lerp(a.vapour_mass_fraction, b.vapour_mass_fraction), lerp(a.slip_speed_m_per_s, b.slip_speed_m_per_s),
          lerp(a.porosity, b.porosity)};
}

}  // namespace kiln::particles
