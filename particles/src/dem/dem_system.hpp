#pragma once
// The soft-sphere DEM engine: particles, contacts, walls, neighbour lists and (optional) contact
// heat, advanced by velocity Verlet for translation and rotation (the scheme of LIGGGHTS
// nve/sphere: half kick, drift, forces, half kick).
//
// Particles are addressed by their external index 0..size()-1, the order ThermalCore and the
// outputs use: add() appends, swap_remove(i) moves the last particle into i, exactly as
// ThermalCore::append / swap_remove do, so both stay in step. Internally the DEM keeps its own
// spatially sorted slot order (see ParticleArrays).
//
// Coupling inside a window of n sub-steps:
//   for each particle i: dem.set_external_force(i, drag + pressure force)   // held for the window
//   dem.set_temperature(i, thermal.temperature_K()[i])                       // if contact heat
//   for (k = 0; k < n; ++k) dem.step();
//   auto heat = dem.take_heat_W(window_s);   // window-average contact + wall heat per particle [W]
//   thermal.advance(t, window_s, gas, heat);
//   dem.set_mass_radius(i, thermal.mass_kg(i), thermal.diameter_m()[i] / 2)
#include <cstdint>
#include <memory>
#include <vector>

#include "cohesion/cohesion_model.hpp"
#include "contact/contact_model.hpp"
#include "contact_heat/contact_heat_model.hpp"
#include "dem/dem_settings.hpp"
#include "core/force_context.hpp"
#include "core/neighbour_list.hpp"
#include "walls/wall.hpp"

namespace kiln::particles::dem {

struct NewParticle {
  Vec3 position, velocity, omega;
  double radius_m = 0;
  double mass_kg = 0;
  double temperature_K = 293.15;
};

class DemSystem {
 public:
  DemSystem(DemSettings settings, std::unique_ptr<contact::ContactModel> contact,
            std::vector<std::unique_ptr<walls::Wall>> walls = {},
            std::unique_ptr<contact_heat::ContactHeatModel> heat = nullptr);
  ~DemSystem();
  DemSystem(DemSystem&&) noexcept;
  DemSystem& operator=(DemSystem&&) noexcept;

  /// Liquid bridges ([cohesion]); without a call none are computed. Lists then reach the largest
  /// rupture distance beyond contact.
  void set_cohesion(std::unique_ptr<cohesion::CohesionModel> model);
  [[nodiscard]] bool has_cohesion() const noexcept { return cohesion_ != nullptr; }
  [[nodiscard]] const cohesion::CohesionModel* cohesion() const noexcept { return cohesion_.get(); }
  /// Surface water of particle i [kg], the liquid its bridges hold (cohesion with liquid =
  /// "surface_water"; set after each window from ThermalCore).
  void set_surface_water(std::size_t i, double kg);
  /// The bridges of the last step (all zero without cohesion).
  [[nodiscard]] const cohesion::BridgeStats& bridge_stats() const noexcept { return bridge_stats_; }
  /// Liquid held in bridges now [kg]: the sum of their volumes times the liquid density.
  [[nodiscard]] double bridge_liquid_kg() const;
  /// Bridges particle i holds now (surface-water cohesion only).
  [[nodiscard]] int bridges(std::size_t i) const { return p_.bridges[slot(i)]; }

  /// OpenMP threads of the force loops (results are identical for a fixed count).
  void set_threads(int threads);
  [[nodiscard]] int threads() const noexcept { return threads_; }

  // Population, by external index.
  [[nodiscard]] std::size_t size() const noexcept { return slot_of_ext_.size(); }
  std::size_t add(const NewParticle& p);
  void swap_remove(std::size_t i);

  [[nodiscard]] Vec3 position(std::size_t i) const { return p_.position(slot(i)); }
  [[nodiscard]] Vec3 velocity(std::size_t i) const { return p_.velocity(slot(i)); }
  [[nodiscard]] Vec3 omega(std::size_t i) const { return p_.omega(slot(i)); }
  [[nodiscard]] Vec3 force(std::size_t i) const;  // total force of the last step [N]
  [[nodiscard]] double radius(std::size_t i) const { return p_.radius[slot(i)]; }
  [[nodiscard]] double mass(std::size_t i) const { return p_.mass[slot(i)]; }
  [[nodiscard]] double temperature(std::size_t i) const { return p_.temperature[slot(i)]; }
  [[nodiscard]] std::int64_t id(std::size_t i) const { return p_.id[slot(i)]; }
  void set_position(std::size_t i, const Vec3& x);
  void set_velocity(std::size_t i, const Vec3& v);
  void set_omega(std::size_t i, const Vec3& w);
  void set_mass_radius(std::size_t i, double mass_kg, double radius_m);
  /// Fluid (or any external) force on particle i, held until changed [N].
  void set_external_force(std::size_t i, const Vec3& f);
  void set_temperature(std::size_t i, double temperature_K);

  /// One DEM step of settings().time_step_s.
  void step();
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::int64_t steps() const noexcept { return steps_; }
  [[nodiscard]] std::int64_t rebuilds() const noexcept { return rebuilds_; }
  [[nodiscard]] const DemSettings& settings() const noexcept { return settings_; }
  void set_time_step(double dt) { settings_.time_step_s = dt; }
  /// Stops all motion for good: velocities become zero, positions, contacts and walls stay as they
  /// are, and each step only advances the time and passes the contact heat of the frozen contacts
  /// (a heat-only study of a settled bed, [dem] frozen_after_s).
  void freeze();
  [[nodiscard]] bool frozen() const noexcept { return frozen_; }
  /// Rebuilds the neighbour lists before the next force evaluation (restart points, tests).
  void request_rebuild() noexcept { needs_rebuild_ = true; }

  /// The time-step check against the smallest particle present (throws nothing).
  [[nodiscard]] TimeStepReport time_step_report() const;

  // Contact heat (all zero without a [contact_heat] model).
  [[nodiscard]] bool has_contact_heat() const noexcept { return heat_ != nullptr; }
  /// True when the temperatures mean something: contact heat changes them, or a thermal core has
  /// set them (set_temperature, e.g. every window of a coupled run). Snapshots then carry them.
  [[nodiscard]] bool has_temperatures() const noexcept { return heat_ != nullptr || temperatures_set_; }
  /// Heat received by each particle since the last call, divided by `window_s` (W, external order);
  /// resets the accumulators.
  std::vector<double> take_heat_W(double window_s);
  /// Sum of |heat| through every contact (pairs and walls) since the last call [J]; resets it. What
  /// the books' round-off scales with: pair heat cancels in the particles' total.
  double take_contact_heat_gross_J();
  /// Heat particle i received since the last take_heat_W [J]: what it takes along when removed
  /// inside a window.
  [[nodiscard]] double pending_heat_J(std::size_t i) const { return p_.heat_J[slot(i)]; }
  /// Heat that left each wall since the start [J] (negative: the wall received heat).
  [[nodiscard]] const std::vector<double>& wall_heat_out_J() const noexcept { return wall_heat_out_J_; }

  // Contacts as output ([dem] output_contacts): the snapshots then carry every touching pair and
  // particle-wall contact with its overlap and elastic normal force (recorded, never used).
  void set_contact_output(bool on);
  [[nodiscard]] bool contact_output() const noexcept { return contact_output_; }
  struct PairContact {
    std::int64_t id_a = 0, id_b = 0;  // particle ids
    double overlap_m = 0, normal_force_N = 0;
  };
  struct WallContact {
    std::int64_t id = 0;
    std::int32_t wall = 0;  // index of the wall in the scene's order
    double overlap_m = 0, normal_force_N = 0;
  };
  [[nodiscard]] std::vector<PairContact> pair_contacts() const;
  [[nodiscard]] std::vector<WallContact> wall_contacts() const;

  // Diagnostics.
  [[nodiscard]] double kinetic_energy_J() const;
  [[nodiscard]] Vec3 linear_momentum() const;
  [[nodiscard]] Vec3 angular_momentum() const;  // about the origin, spin included
  [[nodiscard]] std::size_t contacts() const;   // overlapping listed pairs now
  [[nodiscard]] std::size_t listed_pairs() const noexcept { return pairs_.size(); }
  /// Bytes held per particle by the engine (arrays, lists, history, buffers).
  [[nodiscard]] double bytes_per_particle() const;

  // Internal state, for output, restart and tests.
  [[nodiscard]] const ParticleArrays& arrays() const noexcept { return p_; }
  [[nodiscard]] std::size_t slot(std::size_t i) const { return static_cast<std::size_t>(slot_of_ext_[i]); }
  [[nodiscard]] const std::vector<std::unique_ptr<walls::Wall>>& walls() const noexcept { return walls_; }

  /// Everything needed to continue a run bit for bit (see restart.hpp).
  struct State {
    ParticleArrays particles;
    PairList pairs;
    WallList wall_list;
    double time = 0;
    std::int64_t steps = 0, next_id = 0;
    std::vector<double> wall_heat_out_J;
    std::vector<std::int32_t> build_slot;
    double skin_m = 0;
    Array<double> x0, y0, z0;  // positions at the last rebuild (what the skin check measures from)
    bool needs_rebuild = true;
  };
  [[nodiscard]] State state() const;
  /// With `keep_lists` (a coupled run continued at a window boundary) the lists and their skin
  /// reference carry on as they were, so the run continues exactly as an uninterrupted one; without
  /// (the dem mode's restart points, which rebuild in the writing run too) the lists are rebuilt.
  void restore(State s, bool keep_lists = false);

 private:
  void rebuild();
  void reset_force(std::size_t slot, const Vec3& gravity);
  void force_pass(bool kick_after);  // contact, wall and heat forces (+ the closing half kick)
  void wall_geometry(std::int64_t s0, std::int64_t s1);
  void heat_pass();
  void refresh_frozen_contacts();
  [[nodiscard]] double list_reach_m(double r_max);

  DemSettings settings_;
  std::unique_ptr<contact::ContactModel> contact_;
  std::vector<std::unique_ptr<walls::Wall>> walls_;
  std::unique_ptr<contact_heat::ContactHeatModel> heat_;
  std::vector<const walls::WallThermal*> wall_thermal_;
  std::unique_ptr<cohesion::CohesionModel> cohesion_;
  cohesion::BridgeStats bridge_stats_;
  double reach_ = 0;           // lists reach this far beyond contact (rupture distance, gas-gap cut-off) [m]
  double reach_water_kg_ = 0;  // the largest surface water reach_ was computed for [kg]

  ParticleArrays p_;
  std::vector<std::int32_t> slot_of_ext_;
  std::vector<std::int32_t> build_slot_;  // slot at the last rebuild of each current slot (-1: new)
  Array<double> x0_, y0_, z0_;            // positions at the last rebuild
  CellGrid grid_;
  PairList pairs_, old_pairs_;
  WallList wall_list_, old_wall_list_;
  std::vector<WallContactPoint> wall_geometry_;
  ForceBuffers buffers_;
  std::vector<double> heat_W_, wall_heat_W_, wall_heat_out_J_;
  double contact_heat_gross_J_ = 0;

  int threads_ = 1;
  double time_ = 0;
  double skin_ = 0;
  std::int64_t steps_ = 0, rebuilds_ = 0, next_id_ = 0;
  bool needs_rebuild_ = true, forces_ready_ = false;
  bool temperatures_set_ = false;  // set_temperature was called (has_temperatures)
  bool frozen_ = false;            // freeze(): no motion, heat only
  bool contact_output_ = false;    // set_contact_output
};

}  // namespace kiln::particles::dem
