#include "drag/ganser.hpp"

#include <cmath>

namespace kiln::particles {

GanserShape ganser_shape(double phi) {
  return {1.0 / (1.0 / 3.0 + 2.0 / 3.0 / std::sqrt(phi)), std::pow(10.0, 1.8148 * std::pow(-std::log10(phi), 0.5743))};
}

double ganser_cd_re(double re, const GanserShape& k) {
  const double k12 = k.stokes_factor * k.newton_factor, x = re * k12;
  // Cd Re = K2 [24/(K1 K2) (1 + 0.1118 x^0.6567) + 0.4305 Re x / (x + 3305)]
  return k.newton_factor * (24.0 / k12 * (1.0 + 0.1118 * std::pow(x, 0.6567)) + 0.4305 * re * x / (x + 3305.0));
}

Ganser::Ganser(const Params& p) : shape_(ganser_shape(p.number_or("sphericity", 1.0, Range::left_open(0.0, 1.0)))) {}

}  // namespace kiln::particles
