#pragma once
// Flux limiters psi(r) for bounded (TVD) convection of temperature and vapour mass fraction.
// The face value is phi_U + psi(r)/2 (phi_D - phi_U), r = (phi_U - phi_UU)/(phi_D - phi_U)
// (Sweby, SIAM J. Numer. Anal. 21 (1984) 995). psi <= 2 and psi <= 2r keep the scheme TVD for a
// Courant number up to 1/2 (see ScalarTransport for the step restriction).
#include <span>
#include <string_view>

namespace kiln::fluid {

struct Limiter {
  std::string_view name;
  std::string_view reference;
  double (*psi)(double r);
};

inline double limiter_upwind(double) { return 0.0; }
/// van Leer, J. Comput. Phys. 14 (1974) 361: psi = (r + |r|)/(1 + |r|).
inline double limiter_van_leer(double r) { return r > 0.0 ? 2.0 * r / (1.0 + r) : 0.0; }
/// minmod (Roe 1986): psi = max(0, min(1, r)).
inline double limiter_minmod(double r) { return r > 0.0 ? (r < 1.0 ? r : 1.0) : 0.0; }
/// Monotonised central (van Leer 1977): psi = max(0, min(2r, (1+r)/2, 2)).
inline double limiter_mc(double r) {
  if (r <= 0.0) return 0.0;
  const double a = 2.0 * r;
  const double b = 0.5 * (1.0 + r);
  const double m = a < b ? a : b;
  return m < 2.0 ? m : 2.0;
}
/// Superbee (Roe 1985): psi = max(0, min(2r, 1), min(r, 2)).
inline double limiter_superbee(double r) {
  if (r <= 0.0) return 0.0;
  const double a = 2.0 * r < 1.0 ? 2.0 * r : 1.0;
  const double b = r < 2.0 ? r : 2.0;
  return a > b ? a : b;
}

/// The registry of limiters ([fluid.numerics] scalar_limiter = "...").
std::span<const Limiter> limiters();
/// Throws std::invalid_argument naming the valid limiters (kiln/registry/model_registry.hpp).
const Limiter& limiter_named(std::string_view name);

}  // namespace kiln::fluid
