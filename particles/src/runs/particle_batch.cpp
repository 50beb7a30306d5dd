#include "runs/particle_batch.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <random>
#include <stdexcept>

#include "kiln/scene/quantities.hpp"

namespace kiln::particles {

MoistureKeys moisture_keys(const ThermalCore* core) {
  if (!core || !core->has_drying()) return MoistureKeys::none;
  return core->material().is_droplet() ? MoistureKeys::droplet : MoistureKeys::required;
}

ParticleBatch::ParticleBatch(const SceneFile& scene, MoistureKeys moisture) {
  const auto p = scene.table("particles");
  count_ = static_cast<std::size_t>(p.integer("count", quantity::particle_count));
  diameter_ = Distribution::from_scene(p, "diameter_m", quantity::particle_diameter_m);
  temperature_ = Distribution::from_scene(p, "temperature_K", quantity::temperature_K);
  // Moisture as dry basis (kg water / kg solid) or wet basis (kg water / kg wet particle).
  const bool dry = p.has("moisture_dry_basis"), wet = p.has("moisture_wet_basis");
  if (moisture == MoistureKeys::droplet && (dry || wet))
    p.fail(dry ? "moisture_dry_basis" : "moisture_wet_basis",
           "a pure droplet ([material] dry_density_kg_per_m3 = 0) is all water, its diameter sets its water: remove "
           "the moisture key");
  if (moisture == MoistureKeys::required) {
    if (dry && wet) p.fail("moisture_wet_basis", "give moisture_dry_basis or moisture_wet_basis, not both");
    if (!dry && !wet) p.fail("moisture_dry_basis", "missing; give moisture_dry_basis or moisture_wet_basis");
    wet_basis_ = wet;
    moisture_ = wet ? Distribution::from_scene(p, "moisture_wet_basis", quantity::mass_fraction)
                    : Distribution::from_scene(p, "moisture_dry_basis", Range::non_negative());
  }
  seed_ = static_cast<std::uint64_t>(p.integer_or("seed", 1, Range::non_negative()));
}

ParticleSpec ParticleBatch::next(std::mt19937_64& rng) const {
  ParticleSpec s;
  s.diameter_m = diameter_.sample(rng);
  s.temperature_K = temperature_.sample(rng);
  const double x = moisture_.sample(rng);
  s.moisture_dry_basis = wet_basis_ ? x / (1.0 - x) : x;
  return s;
}

void ParticleBatch::for_each(const std::function<void(const ParticleSpec&)>& visit) const {
  std::mt19937_64 rng(seed_);
  for (std::size_t i = 0; i < count_; ++i) visit(next(rng));
}

ParticleSpec ParticleBatch::first() const {
  std::mt19937_64 rng(seed_);
  return next(rng);
}

bool ParticleBatch::identical() const noexcept {
  return diameter_.constant() && temperature_.constant() && moisture_.constant();
}

std::vector<ParticleSpec> ParticleBatch::draw() const {
  std::vector<ParticleSpec> specs;
  specs.reserve(count_);
  for_each([&](const ParticleSpec& s) { specs.push_back(s); });
  return specs;
}

namespace {

[[noreturn]] void refuse_particle(const SceneFile& scene, const ThermalCore& core, const std::invalid_argument& e) {
  scene.table("particles").fail(core.has_drying() ? "moisture_dry_basis" : "diameter_m", e.what());
}

}  // namespace

void append_particle(const SceneFile& scene, ThermalCore& core, const ParticleSpec& spec) {
  try {
    core.append(spec);
  } catch (const std::invalid_argument& e) {
    refuse_particle(scene, core, e);
  }
}

void append_inserted(ThermalCore& core, const ParticleSpec& spec, const SourceWhere& where) {
  try {
    core.append(spec);
  } catch (const std::invalid_argument& e) {
    throw SceneError(where, fmt::format("[[insertion]] moisture_dry_basis: {}", e.what()));
  }
}

double check_particles(const SceneFile& scene, const ParticleBatch& batch, const ThermalCore* core) {
  double largest = 0;
  const auto check = [&](const ParticleSpec& spec) {
    largest = std::max(largest, spec.diameter_m);
    if (!core) return;
    try {
      core->check(spec);
    } catch (const std::invalid_argument& e) {
      refuse_particle(scene, *core, e);
    }
  };
  if (batch.identical()) check(batch.first());  // one stands for all
  else batch.for_each(check);
  return largest;
}

}  // namespace kiln::particles
