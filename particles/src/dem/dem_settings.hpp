#pragma once
// The [dem] table: time step, gravity, neighbour skin, periodic box and the time-step guard.
#include "contact/contact_model.hpp"
#include "core/domain.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles::dem {

struct DemSettings {
  double time_step_s = 1e-5;
  Vec3 gravity{0, 0, -9.81};
  double skin_m = 0;               // 0: a tenth of the largest diameter, chosen at the first rebuild
  Domain domain;                   // periodic box (only periodic directions are used)
  double max_step_fraction = 0.2;  // refuse dt above this fraction of min(Rayleigh, contact duration)
  bool allow_large_time_step = false;
  double impact_speed_m_per_s = 1.0;  // speed at which the contact duration is evaluated

  /// Reads [dem]; errors name file:line and key.
  static DemSettings from_scene(const Params& p);
};

/// The check reported at the start of a run.
struct TimeStepReport {
  contact::TimeScales scales;
  double limit_s = 0;  // max_step_fraction * min(scales)
  bool too_large = false;
  [[nodiscard]] std::string describe(double dt) const;
};

/// Compares dt with the Rayleigh step and the contact duration of the smallest particle.
TimeStepReport check_time_step(const DemSettings& s, const contact::ContactModel& model, double min_radius_m,
                               double min_mass_kg);

}  // namespace kiln::particles::dem
