#include "runs/prescribed_gas.hpp"

#include <algorithm>

#include "kiln/scene/humidity.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::particles {

namespace {

GasSample read_gas(const Params& p, const GasSample& fallback) {
  GasSample g;
  g.temperature_K = p.number_or("temperature_K", fallback.temperature_K, quantity::temperature_K);
  g.pressure_Pa = p.number_or("pressure_Pa", fallback.pressure_Pa, quantity::pressure_Pa);
  // Humidity as relative humidity (at the row's temperature) or as the vapour mass fraction.
  g.vapour_mass_fraction = read_vapour_mass_fraction(p, g.temperature_K, g.pressure_Pa, fallback.vapour_mass_fraction);
  g.slip_speed_m_per_s = p.number_or("slip_speed_m_per_s", fallback.slip_speed_m_per_s, quantity::speed_m_per_s);
  g.porosity = p.number_or("porosity", fallback.porosity, Range::left_open(0.0, 1.0));
  return g;
}

}  // namespace

PrescribedGas PrescribedGas::from_scene(const SceneFile& scene) {
  const auto table = scene.table("prescribed_gas");
  GasSample base;
  base.temperature_K = table.number("temperature_K", quantity::temperature_K);
  base = read_gas(table, base);
  PrescribedGas gas;
  gas.rows_.push_back({0.0, base});
  for (const auto& row : table.tables("schedule")) {
    const double t = row.number("time_s", quantity::time_s);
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
