#include "kiln/properties/air.hpp"

#include <cmath>

namespace kiln::air {

namespace {
constexpr double T0 = 273.15;  // K

double sutherland(double T, double value_at_T0, double S) {
  return value_at_T0 * std::pow(T / T0, 1.5) * (T0 + S) / (T + S);
}
}  // namespace

double viscosity(double T) { return sutherland(T, 1.7194116e-5, 124.27); }

double conductivity(double T) { return sutherland(T, 0.024276127, 178.36); }

double heat_capacity(double T) {
  return 1049.93721 + T * (-0.357679526 + T * (8.14015751e-4 + T * -3.57658848e-7));
}

}  // namespace kiln::air
