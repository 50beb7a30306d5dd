#include "solver/settings.hpp"

#include <vector>

#include "equations/limiters.hpp"
#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/humidity.hpp"
#include "kiln/scene/quantities.hpp"
#include "kiln/scene/vectors.hpp"

namespace kiln::fluid {

FluidSettings read_settings(const Params& fluid, double gas_pressure_Pa) {
  FluidSettings s;
  const auto g = fluid.numbers_or("gravity_m_s2", {0, 0, 0}, Range::any(), 3);
  for (int d = 0; d < 3; ++d) s.gravity_m_s2[d] = g[static_cast<std::size_t>(d)];
  s.energy = fluid.boolean_or("energy", true);
  s.vapour_given = fluid.has("vapour");
  s.vapour = fluid.boolean_or("vapour", true);
  s.vapour_mass_source_in_continuity = fluid.boolean_or("vapour_mass_source_in_continuity", true);

  if (const auto t = fluid.optional_table("initial")) {
    s.initial_velocity_m_s = read_velocity_or(*t, "velocity_m_s", {0, 0, 0});
    s.initial_temperature_K = t->number_or("temperature_K", s.initial_temperature_K, quantity::temperature_K);
    s.initial_vapour_mass_fraction = read_vapour_mass_fraction(*t, s.initial_temperature_K, gas_pressure_Pa, 0.0);
  }
  if (const auto t = fluid.optional_table("time")) {
    s.time.where = t->where();
    s.time.fixed_step_s = t->number_or("time_step_s", 0.0, Range::non_negative());
    s.time.courant = t->number_or("courant", s.time.courant, Range::left_open(0, 20));
    s.time.max_courant = t->number_or("max_courant", s.time.max_courant, Range::left_open(0, 100));
    s.time.max_step_s = t->number_or("max_time_step_s", s.time.max_step_s, Range::positive());
  }
  if (const auto t = fluid.optional_table("numerics")) {
    const std::string scheme = t->choice_or("momentum_scheme", "limited", {"central", "limited", "upwind"});
    s.momentum.scheme = scheme == "central" ? MomentumScheme::central
                        : scheme == "upwind" ? MomentumScheme::upwind
                                             : MomentumScheme::limited;
    s.momentum.krylov = t->choice_or("momentum_solver", "gauss_seidel", {"gauss_seidel", "bicgstab"}) == "bicgstab";
    s.momentum.tolerance = t->number_or("momentum_tolerance", s.momentum.tolerance, Range::open(0, 1));
    s.momentum.max_iterations =
        static_cast<int>(t->integer_or("momentum_max_iterations", s.momentum.max_iterations, Range::closed(1, 100000)));
    s.pressure.relative_tolerance = t->number_or("pressure_tolerance", s.pressure.relative_tolerance, Range::open(0, 1));
    s.pressure.max_iterations =
        static_cast<int>(t->integer_or("pressure_max_iterations", s.pressure.max_iterations, Range::closed(1, 100000)));
    s.scalar_limiter = entry_named_or(limiters(), "limiter", *t, "scalar_limiter", s.scalar_limiter).name;
  }
  return s;
}

}  // namespace kiln::fluid
