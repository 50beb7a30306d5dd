#pragma once
// Putting particles into a DEM run ([[insertion]] type = "..." in the scene).
//
// pack:  N particles at random positions without overlap inside a box or a cylinder, all at once
//        (random sequential addition; then they settle under gravity).
// inlet: a mass flow [kg/s] through a rectangular face, for continuous dryers; particles enter at
//        random points of the face with the given velocity, placed only where they overlap nothing.
// Sizes come from a Distribution (monodisperse, discrete, log-normal, ...; state/distribution.hpp).
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "dem/dem_system.hpp"
#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/params.hpp"
#include "state/distribution.hpp"

namespace kiln::particles::insertion {

using dem::Vec3;

/// What the scene says every inserted particle starts with besides its place and size.
struct StartState {
  Vec3 velocity, omega;
  double temperature_K = 293.15;
  double moisture_dry_basis = 0;  // for ThermalCore::append (ignored by the DEM)
  SourceWhere moisture_where;     // where the scene gives it, for a particle the thermal core refuses
};

class Inserter {
 public:
  virtual ~Inserter() = default;
  /// Adds the particles due in [t, t + dt] to `dem`; returns their external indices (appended at
  /// the end, so the caller appends the same particles to ThermalCore in that order).
  virtual std::vector<std::size_t> insert(dem::DemSystem& dem, double t, double dt) = 0;
  /// Mass inserted so far [kg] (for the ledger).
  [[nodiscard]] double inserted_mass_kg() const noexcept { return inserted_kg_; }
  [[nodiscard]] const StartState& start() const noexcept { return start_; }
  /// Random state, for restarts that continue identically.
  [[nodiscard]] virtual std::string random_state() const = 0;
  virtual void set_random_state(const std::string& s) = 0;
  /// The particles' density from [material]; an inserter checks what depends on it.
  virtual void set_density(double density_kg_per_m3) { density_ = density_kg_per_m3; }
  /// Refuses (SceneError) a place where this inserter would put particles outside one of the walls.
  virtual void check_walls(const std::vector<std::unique_ptr<walls::Wall>>& /*walls*/) const {}
  /// Moisture [kg/kg dry] of the k-th particle the last insert() added (the scene's unless a file
  /// gives one per particle).
  [[nodiscard]] virtual double moisture_dry_basis(std::size_t /*k*/) const { return start_.moisture_dry_basis; }

 protected:
  StartState start_;
  double density_ = 0;  // dry particle density [kg/m^3] from [material]
  double inserted_kg_ = 0;
};

/// A region particles are packed into (box, or cylinder along an axis through `base`).
struct Region {
  bool cylinder = false;
  Vec3 lo, hi;           // box
  Vec3 base, axis;       // cylinder: base centre and unit axis
  double radius = 0, length = 0;
  /// A uniformly random centre at which a sphere of radius r lies wholly inside.
  [[nodiscard]] Vec3 sample(double r, std::mt19937_64& rng) const;
  [[nodiscard]] double volume() const;
};

/// Random sequential addition of spheres with the given radii into `region`, avoiding each other and
/// the spheres in `existing` (centre, radius). Returns the centres placed, in order; stops early
/// (fewer centres) when `max_attempts` tries in a row fail.
std::vector<Vec3> pack_spheres(const Region& region, const std::vector<double>& radii,
                               const std::vector<std::pair<Vec3, double>>& existing, std::mt19937_64& rng,
                               int max_attempts = 20000);

class Pack final : public Inserter {
 public:
  explicit Pack(const Params& p);
  std::vector<std::size_t> insert(dem::DemSystem& dem, double t, double dt) override;
  void check_walls(const std::vector<std::unique_ptr<walls::Wall>>& walls) const override;
  [[nodiscard]] std::string random_state() const override;
  void set_random_state(const std::string& s) override;

 private:
  Region region_;
  std::int64_t count_ = 0;
  double at_s_ = 0;
  bool done_ = false;
  Distribution diameter_ = Distribution::fixed(0);
  std::mt19937_64 rng_;
  SourceWhere where_, region_where_;
};

class MassInlet final : public Inserter {
 public:
  explicit MassInlet(const Params& p);
  std::vector<std::size_t> insert(dem::DemSystem& dem, double t, double dt) override;
  void set_density(double density_kg_per_m3) override;
  void check_walls(const std::vector<std::unique_ptr<walls::Wall>>& walls) const override;
  /// The largest mass flow [kg/s] the face can take in at the scene's inflow speed.
  [[nodiscard]] double max_rate_kg_per_s() const;
  [[nodiscard]] std::string random_state() const override;
  void set_random_state(const std::string& s) override;
  [[nodiscard]] double owed_mass_kg() const noexcept { return budget_kg_; }

 private:
  Vec3 origin_, edge1_, edge2_, normal_;
  double rate_kg_per_s_ = 0, start_s_ = 0, stop_s_ = 0;
  Distribution diameter_ = Distribution::fixed(0);
  std::mt19937_64 rng_;
  double budget_kg_ = 0;      // mass due but not yet inserted
  double next_diameter_ = 0;  // the next particle's size, drawn in advance
  SourceWhere rate_where_, origin_where_;
};

/// file: the particles of a text file, all at `time_s` where the file puts them (a bed settled by
/// another run, cases/coke_silo/make_bed.py), with per-particle velocity, size, temperature and
/// moisture when the file has those columns (docs/dem.md).
class FromFile final : public Inserter {
 public:
  explicit FromFile(const Params& p);
  std::vector<std::size_t> insert(dem::DemSystem& dem, double t, double dt) override;
  void check_walls(const std::vector<std::unique_ptr<walls::Wall>>& walls) const override;
  [[nodiscard]] double moisture_dry_basis(std::size_t k) const override { return rows_[k].moisture_dry_basis; }
  [[nodiscard]] std::string random_state() const override { return done_ ? "done" : "due"; }
  void set_random_state(const std::string& s) override { done_ = s == "done"; }

  struct Row {
    Vec3 position, velocity;
    double diameter_m = 0, temperature_K = 0, moisture_dry_basis = 0;
    std::size_t line = 0;
  };

 private:
  std::vector<Row> rows_;
  double at_s_ = 0;
  bool done_ = false;
  SourceWhere where_;
  std::string file_;
};

/// The insertion family: one row per type.
std::span<const ModelEntry<Inserter>> insertion_types();

}  // namespace kiln::particles::insertion
