#pragma once
// [particles] of a run without DEM motion: how many particles and how their size, temperature
// and moisture are distributed.
#include <functional>
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "state/distribution.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

/// What [particles] says about water: nothing to say (no drying model), a moisture the scene must
/// give (particles with solids and a drying model), or none allowed (pure droplets are all water).
enum class MoistureKeys { none, required, droplet };

/// The moisture keys a thermal core needs (none without one).
MoistureKeys moisture_keys(const ThermalCore* core);

/// The distributions of [particles], read and checked once; the particles are drawn from them one
/// at a time (seeded, so the same scene gives the same batch), so a scene check need not hold them.
class ParticleBatch {
 public:
  ParticleBatch(const SceneFile& scene, MoistureKeys moisture);
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  /// Calls `visit` with every particle in order.
  void for_each(const std::function<void(const ParticleSpec&)>& visit) const;
  [[nodiscard]] std::vector<ParticleSpec> draw() const;
  /// Every particle is the same (no distribution in the table).
  [[nodiscard]] bool identical() const noexcept;
  /// The first particle for_each visits.
  [[nodiscard]] ParticleSpec first() const;

 private:
  [[nodiscard]] ParticleSpec next(std::mt19937_64& rng) const;

  std::size_t count_ = 0;
  std::uint64_t seed_ = 1;
  Distribution diameter_ = Distribution::fixed(0), temperature_ = Distribution::fixed(0),
               moisture_ = Distribution::fixed(0);
  bool wet_basis_ = false;
};

/// Appends `spec` to `core`; a particle the core refuses is a [particles] scene error.
void append_particle(const SceneFile& scene, ThermalCore& core, const ParticleSpec& spec);
/// Appends a particle an [[insertion]] placed; one the core refuses is a scene error at the
/// inserter's moisture_dry_basis (`where`).
void append_inserted(ThermalCore& core, const ParticleSpec& spec, const SourceWhere& where);
/// Checks every particle of the batch as append_particle would (when there is a core), one at a
/// time, without holding them (a --check of 5e7 particles); returns the largest diameter [m].
double check_particles(const SceneFile& scene, const ParticleBatch& batch, const ThermalCore* core);

}  // namespace kiln::particles
