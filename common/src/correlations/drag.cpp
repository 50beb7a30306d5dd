// The drag correlations of kiln/correlations/drag.hpp (papers and equations there). The operation
// order of each expression is the one the committed expected outputs were produced with: keep it.
#include "kiln/correlations/drag.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "kiln/units/constants.hpp"

namespace kiln::drag {

double particle_reynolds(double rho, double d, double slip, double mu) { return rho * d * slip / mu; }

double stokes_coefficient(double mu, double d) { return 3.0 * constants::pi * mu * d; }

double beta_from_cd_re(double cd_re, double mu, double d) { return constants::pi / 8.0 * mu * d * cd_re; }

double per_volume(double beta, double eps, double d) { return (1.0 - eps) / (constants::pi / 6.0 * d * d * d) * beta; }

double schiller_naumann_cd_re(double re) { return std::max(24.0 * (1.0 + 0.15 * std::pow(re, 0.687)), 0.44 * re); }

double schiller_naumann_beta(double, double re, double mu, double d) {
  return beta_from_cd_re(schiller_naumann_cd_re(re), mu, d);
}

double wen_yu_cd_re(double x) { return x < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(x, 0.687)) : 0.44 * x; }

double wen_yu_beta(double eps, double re, double mu, double d) {
  const double x = eps * re;
  return beta_from_cd_re(wen_yu_cd_re(x), mu, d) * std::pow(eps, -2.65);
}

double ergun_beta(double eps, double re, double mu, double d) {
  return constants::pi * mu * d / 6.0 * (150.0 * (1.0 - eps) / eps + 1.75 * re);
}

double gidaspow_beta(double eps, double re, double mu, double d) {
  return eps < 0.8 ? ergun_beta(eps, re, mu, d) : wen_yu_beta(eps, re, mu, d);
}

double huilin_gidaspow_ergun_weight(double eps) { return std::atan(150.0 * 1.75 * (0.8 - eps)) / constants::pi + 0.5; }

double huilin_gidaspow_beta(double eps, double re, double mu, double d) {
  const double psi = huilin_gidaspow_ergun_weight(eps);
  return psi * ergun_beta(eps, re, mu, d) + (1.0 - psi) * wen_yu_beta(eps, re, mu, d);
}

double di_felice_exponent(double x) {
  if (!(x > 0.0)) return 3.7;  // log10 x -> -inf: the exponential vanishes
  const double a = 1.5 - std::log10(x);
  return 3.7 - 0.65 * std::exp(-0.5 * a * a);
}

double di_felice_cd_re(double x) {
  const double b = 0.63 * std::sqrt(x) + 4.8;
  return b * b;
}

double di_felice_beta(double eps, double re, double mu, double d) {
  const double x = eps * re;
  return beta_from_cd_re(di_felice_cd_re(x), mu, d) * std::pow(eps, 2.0 - di_felice_exponent(x));
}

namespace {
const double gibilaro_factor = std::pow(0.4, 1.8) / 3.0;  // Ergun at eps = 0.4 carried by eps^-1.8
}

double richardson_zaki_exponent(double eps, double re) {
  const double cd_s = schiller_naumann_cd_re(re) / re;
  return 2.8 - std::log(gibilaro_factor / cd_s * (7.0 + 600.0 * (1.0 - 0.4) / (eps * re))) / std::log(eps);
}

double richardson_zaki_cd_re(double eps, double re) {
  return gibilaro_factor * (7.0 * re + 600.0 * (1.0 - 0.4) / eps) * std::pow(eps, -2.8);
}

double richardson_zaki_beta(double eps, double re, double mu, double d) {
  return eps * beta_from_cd_re(richardson_zaki_cd_re(eps, re), mu, d);
}

GanserShape ganser_shape(double phi) {
  return {1.0 / (1.0 / 3.0 + 2.0 / 3.0 / std::sqrt(phi)), std::pow(10.0, 1.8148 * std::pow(-std::log10(phi), 0.5743))};
}

double ganser_cd_re(double re, const GanserShape& k) {
  const double k12 = k.stokes_factor * k.newton_factor, x = re * k12;
  // Cd Re = K2 [24/(K1 K2) (1 + 0.1118 x^0.6567) + 0.4305 Re x / (x + 3305)]
  return k.newton_factor * (24.0 / k12 * (1.0 + 0.1118 * std::pow(x, 0.6567)) + 0.4305 * re * x / (x + 3305.0));
}

namespace {

struct Band {
  double re_max, a1, a2, a3;
};

// Morsi & Alexander 1972, Table 1 (as tabulated in the ANSYS Fluent theory guide, eq. 12-57).
constexpr std::array<Band, 8> morsi_alexander_bands{{
    {0.1, 0.0, 24.0, 0.0},
    {1.0, 3.690, 22.73, 0.0903},
    {10.0, 1.222, 29.1667, -3.8889},
    {100.0, 0.6167, 46.50, -116.67},
    {1000.0, 0.3644, 98.33, -2778.0},
    {5000.0, 0.357, 148.62, -4.75e4},
    {10000.0, 0.46, -490.546, 57.87e4},
    {1e300, 0.5191, -1662.5, 5.4167e6},
}};

}  // namespace

double morsi_alexander_cd_re(double re) {
  for (const auto& r : morsi_alexander_bands)
    if (re < r.re_max) return r.a1 * re + r.a2 + (r.a3 != 0.0 ? r.a3 / re : 0.0);
  const auto& r = morsi_alexander_bands.back();
  return r.a1 * re + r.a2 + r.a3 / re;
}

double morsi_alexander_beta(double, double re, double mu, double d) {
  return beta_from_cd_re(morsi_alexander_cd_re(re), mu, d);
}

}  // namespace kiln::drag
