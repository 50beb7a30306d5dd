#include "kiln/properties/water.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kiln::water {

namespace {

// Wagner & Pruss (1993), Table 2.1 and eqs. 2.5 to 2.7.
constexpr double a[6] = {-7.85951783, 1.84408259, -11.7866497, 22.6807411, -15.9618719, 1.80122502};
constexpr double b[6] = {1.99274064, 1.09965342, -0.510839303, -1.75493479, -45.5170352, -6.74694450e5};
constexpr double c[6] = {-2.03150240, -2.68302940, -5.38626492, -17.2991605, -44.7586581, -63.9201063};

double tau_of(double T) { return std::max(1.0 - T / critical_temperature, 1e-12); }

// ln(p/pc) * T/Tc as a polynomial in tau and its tau-derivative.
struct WagnerSum {
  double value;
  double d_dtau;
};

WagnerSum wagner_sum(double tau) {
  const double s = std::sqrt(tau);
  const double t3 = tau * tau * tau;
  const double value = a[0] * tau + a[1] * tau * s + a[2] * t3 + a[3] * t3 * s + a[4] * t3 * tau +
                       a[5] * t3 * t3 * tau * s;
  const double d = a[0] + 1.5 * a[1] * s + 3.0 * a[2] * tau * tau + 3.5 * a[3] * tau * tau * s +
                   4.0 * a[4] * t3 + 7.5 * a[5] * t3 * t3 * s;
  return {value, d};
}

}  // namespace

double saturation_pressure(double T) {
  if (T >= critical_temperature) return critical_pressure;
  const double tau = tau_of(T);
  return critical_pressure * std::exp(critical_temperature / T * wagner_sum(tau).value);
}

double saturation_pressure_slope(double T) {
  if (T >= critical_temperature) return 0.0;
  const double tau = tau_of(T);
  const auto w = wagner_sum(tau);
  const double Tc = critical_temperature;
  // d/dT [Tc/T * S(tau)] with dtau/dT = -1/Tc
  const double dlnp_dT = -Tc / (T * T) * w.value - w.d_dtau / T;
  return saturation_pressure(T) * dlnp_dT;
}

double saturated_liquid_density(double T) {
  const double tau = tau_of(std::min(T, critical_temperature));
  const double t13 = std::cbrt(tau);
  const double sum = b[0] * t13 + b[1] * t13 * t13 + b[2] * std::pow(tau, 5.0 / 3.0) +
                     b[3] * std::pow(tau, 16.0 / 3.0) + b[4] * std::pow(tau, 43.0 / 3.0) +
                     b[5] * std::pow(tau, 110.0 / 3.0);
  return critical_density * (1.0 + sum);
}

double saturated_vapour_density(double T) {
  const double tau = tau_of(std::min(T, critical_temperature));
  const double sum = c[0] * std::pow(tau, 2.0 / 6.0) + c[1] * std::pow(tau, 4.0 / 6.0) +
                     c[2] * std::pow(tau, 8.0 / 6.0) + c[3] * std::pow(tau, 18.0 / 6.0) +
                     c[4] * std::pow(tau, 37.0 / 6.0) + c[5] * std::pow(tau, 71.0 / 6.0);
  return critical_density * std::exp(sum);
}

double latent_heat(double T) {
  if (T >= critical_temperature) return 0.0;
  return T * (1.0 / saturated_vapour_density(T) - 1.0 / saturated_liquid_density(T)) *
         saturation_pressure_slope(T);
}

namespace {

// Values and slopes at equally spaced nodes; cubic Hermite between them.
struct LatentHeatTable {
  static constexpr double T_min = 200.0, T_max = 620.0, spacing = 0.25;
  std::vector<double> value, slope;
  LatentHeatTable() {
    const auto n = static_cast<std::size_t>((T_max - T_min) / spacing) + 1;
    value.resize(n);
    slope.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double T = T_min + spacing * static_cast<double>(i), h = 1e-3;
      value[i] = latent_heat(T);
      slope[i] = (latent_heat(T + h) - latent_heat(T - h)) / (2 * h);
    }
  }
};

}  // namespace

double latent_heat_tabulated(double T) {
  static const LatentHeatTable table;
  if (!(T >= LatentHeatTable::T_min && T < LatentHeatTable::T_max - LatentHeatTable::spacing)) return latent_heat(T);
  const double x = (T - LatentHeatTable::T_min) / LatentHeatTable::spacing;
  const auto i = static_cast<std::size_t>(x);
  const double u = x - static_cast<double>(i), h = LatentHeatTable::spacing;
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * table.value[i] + (u3 - 2 * u2 + u) * h * table.slope[i] +
         (-2 * u3 + 3 * u2) * table.value[i + 1] + (u3 - u2) * h * table.slope[i + 1];
}

double saturation_temperature(double p) {
  if (p >= critical_pressure) return critical_temperature;
  // Newton on ln p_sat(T) = ln p, monotone and convex enough from a 373 K start.
  double T = 373.15;
  const double target = std::log(std::max(p, 1e-3));
  for (int i = 0; i < 60; ++i) {
    const double ps = saturation_pressure(T);
    const double step = (std::log(ps) - target) / (saturation_pressure_slope(T) / ps);
    T = std::clamp(T - step, 150.0, critical_temperature - 1e-9);
    if (std::abs(step) < 1e-12 * T) break;
  }
  return T;
}

}  // namespace kiln::water
