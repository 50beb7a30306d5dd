#include "standalone/particle_batch.hpp"

#include <random>

#include "state/distribution.hpp"

namespace kiln::particles {

namespace {

// Moisture as dry basis (kg water / kg solid) or wet basis (kg water / kg wet particle).
Distribution moisture_distribution(const Params& p, bool& wet_basis) {
  const bool dry = p.has("moisture_dry_basis"), wet = p.has("moisture_wet_basis");
  if (dry && wet) p.fail("moisture_wet_basis", "give moisture_dry_basis or moisture_wet_basis, not both");
  if (!dry && !wet) p.fail("moisture_dry_basis", "missing; give moisture_dry_basis or moisture_wet_basis");
  wet_basis = wet;
  return wet ? Distribution::from_scene(p, "moisture_wet_basis", Range::right_open(0.0, 1.0))
             : Distribution::from_scene(p, "moisture_dry_basis", Range::non_negative());
}

}  // namespace

std::vector<ParticleSpec> particle_specs_from_scene(const SceneFile& scene, bool has_drying) {
  const auto p = scene.table("particles");
  const auto count = static_cast<std::size_t>(p.integer("count", Range::closed(1, 5e7)));
  const auto diameter = Distribution::from_scene(p, "diameter_m", Range::closed(1e-7, 1.0));
  const auto temperature = Distribution::from_scene(p, "temperature_K", Range::closed(200.0, 2000.0));
  bool wet_basis = false;
  const auto moisture = has_drying ? moisture_distribution(p, wet_basis) : Distribution::fixed(0.0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(p.integer_or("seed", 1, Range::non_negative())));
  std::vector<ParticleSpec> specs(count);
  for (auto& s : specs) {
    s.diameter_m = diameter.sample(rng);
    s.temperature_K = temperature.sample(rng);
    const double x = moisture.sample(rng);
    s.moisture_dry_basis = wet_basis ? x / (1.0 - x) : x;
  }
  return specs;
}

}  // namespace kiln::particles
