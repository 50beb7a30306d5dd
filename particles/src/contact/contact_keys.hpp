#pragma once
// Scene keys every contact model shares: friction coefficients of particle pairs and of walls.
#include "contact/contact_model.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles::contact {

struct FrictionPair {
  Friction particles;  // particle-particle
  Friction walls;      // particle-wall (defaults to the particle values)
};

/// Reads friction, rolling_friction, wall_friction, wall_rolling_friction.
inline FrictionPair read_friction(const Params& p) {
  FrictionPair f;
  f.particles.sliding = p.number("friction", Range::non_negative());
  f.particles.rolling = p.number_or("rolling_friction", 0.0, Range::non_negative());
  f.walls.sliding = p.number_or("wall_friction", f.particles.sliding, Range::non_negative());
  f.walls.rolling = p.number_or("wall_rolling_friction", f.particles.rolling, Range::non_negative());
  return f;
}

/// Restitution of pairs and of walls, e in (0, 1].
inline std::pair<double, double> read_restitution(const Params& p) {
  const double e = p.number("restitution", Range::left_open(0, 1));
  return {e, p.number_or("wall_restitution", e, Range::left_open(0, 1))};
}

}  // namespace kiln::particles::contact
