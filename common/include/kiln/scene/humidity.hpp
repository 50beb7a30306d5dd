#pragma once
// The humidity of a gas in a scene table, given as relative_humidity or as vapour_mass_fraction
// (alternatives: one or none), read the same way by [prescribed_gas], [fluid.initial] and inlets.
#include <string_view>

#include "kiln/scene/params.hpp"

namespace kiln {

/// The vapour mass fraction [kg/kg] of the gas of table `t` at temperature T [K] and pressure p [Pa];
/// `fallback` when the table gives neither key. Refuses both keys together, a relative humidity
/// outside [0, 1] and one whose vapour pressure (relative humidity x p_sat(T)) is not below p.
double read_vapour_mass_fraction(const Params& t, double temperature_K, double pressure_Pa, double fallback,
                                 std::string_view humidity_key = "relative_humidity",
                                 std::string_view fraction_key = "vapour_mass_fraction");

}  // namespace kiln
