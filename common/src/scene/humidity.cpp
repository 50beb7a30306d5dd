#include "kiln/scene/humidity.hpp"

#include <fmt/format.h>

#include "kiln/properties/humid_air.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln {

double read_vapour_mass_fraction(const Params& t, double temperature_K, double pressure_Pa, double fallback,
                                 std::string_view humidity_key, std::string_view fraction_key) {
  const bool has_rh = t.has(humidity_key), has_y = t.has(fraction_key);
  if (has_rh && has_y)
    t.fail(humidity_key, fmt::format("{} and {} are alternatives: give one, not both", humidity_key, fraction_key));
  if (has_y) return t.number(fraction_key, quantity::mass_fraction);
  if (!has_rh) return fallback;
  const double rh = t.number(humidity_key, quantity::relative_humidity);
  const double p_sat = water::saturation_pressure(temperature_K);
  if (rh * p_sat >= pressure_Pa)
    t.fail(humidity_key,
           fmt::format("{} = {:g} at {:g} K is a vapour pressure of {:.4g} kPa (p_sat = {:.4g} kPa), not below the gas "
                       "pressure of {:.4g} kPa: no gas holds it (below {:.1f} K, where p_sat reaches that pressure, any "
                       "relative humidity fits)",
                       humidity_key, rh, temperature_K, 1e-3 * rh * p_sat, 1e-3 * p_sat, 1e-3 * pressure_Pa,
                       water::saturation_temperature(pressure_Pa)));
  return humid_air::vapour_mass_fraction_at(temperature_K, pressure_Pa, rh);
}

}  // namespace kiln
