#pragma once
// Cohesion between particles and between particles and walls ([cohesion] model = "..." in the
// scene): liquid bridges. Absent table, absent model: the DEM then computes nothing of this.
//
// One virtual call per step: each model runs the shared bridge loops of bridge_kernel.hpp with its
// own capillary law inlined. The laws themselves are pure functions (liquid_bridge.hpp).
#include <cstdint>
#include <vector>

#include "core/force_context.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles::cohesion {

/// The liquid of the bridges and where it comes from ([cohesion] keys shared by every model).
struct BridgeLiquid {
  double surface_tension_N_per_m = 0.0728;  // water at 20 C
  double contact_angle_rad = 0;
  double viscosity_Pa_s = 1.002e-3;         // water at 20 C
  double density_kg_per_m3 = 998.2;
  /// Lubrication forces use H = max(H, ratio x viscous radius): contact at asperities, and the
  /// 1/H law stays finite at contact.
  double min_separation_ratio = 0.01;
  /// Bridges whose V / R^3 falls below this rupture (below the capillary fits' range).
  double min_volume_ratio = 1e-5;
  /// true: bridges hold the particles' own surface water; false: the seed's fixed volume.
  bool from_surface_water = false;
  /// Fixed volume: V_lb = volume_fraction x (4/3) pi R^3 of the capillary radius R
  /// ([cohesion] liquid_volume_percent / 100).
  double volume_fraction = 0;
  /// Surface water: the fraction of a bridged particle's surface water that is in its bridges,
  /// shared equally among them.
  double bridged_water_fraction = 1;

  [[nodiscard]] static BridgeLiquid from_scene(const Params& p);
};

/// What the bridges of the last step were.
struct BridgeStats {
  std::int64_t pair_bridges = 0;
  std::int64_t wall_bridges = 0;
  double capillary_force_sum_N = 0;  // sum of the bridges' capillary forces
};

struct BridgeContext {
  dem::ParticleArrays& p;
  dem::PairList& pairs;
  const dem::Domain& domain;
  dem::WallList& walls;
  const std::vector<dem::WallContactPoint>& geometry;  // one per wall candidate of this step
};

/// The pair bridges act inside the contact loop (PairForceHook: they share its geometry, memory
/// traffic and threads), the wall bridges after the wall contacts of each slot range.
class CohesionModel : public dem::PairForceHook {
 public:
  explicit CohesionModel(const Params& p) : liquid_(BridgeLiquid::from_scene(p)) {}
  /// Before a step's force loops (serial): state for `ranges` owner ranges; with surface water also
  /// which bridges exist and how many each particle holds (needs this step's wall geometry).
  virtual void begin_step(BridgeContext& c, int ranges) const = 0;
  /// Bridges of the wall candidates of slots [s0, s1), with the state of range `range`.
  virtual void wall_bridges(BridgeContext& c, std::int64_t s0, std::int64_t s1, int range) const = 0;
  /// The bridges of the last step.
  [[nodiscard]] virtual BridgeStats stats() const = 0;
  [[nodiscard]] const BridgeLiquid& liquid() const noexcept { return liquid_; }
  /// Largest rupture distance of any bridge among particles up to `max_radius_m` holding up to
  /// `max_surface_water_kg` of surface water [m]: how far the neighbour lists must reach beyond contact.
  [[nodiscard]] double max_rupture_distance_m(double max_radius_m, double max_surface_water_kg) const;
  /// Largest step that integrates the normal viscous force stably for a particle of this radius and
  /// mass, 2 m* / c_n at H_min (c_n of seed eq. 18; the same for two equal spheres and for a sphere at a
  /// wall: m r_ratio / (3 pi mu r)) [s]; infinite without viscosity.
  [[nodiscard]] double viscous_time_step_s(double radius_m, double mass_kg) const;

 protected:
  BridgeLiquid liquid_;
};

}  // namespace kiln::particles::cohesion
