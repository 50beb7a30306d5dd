#pragma once
// Boundary conditions on the six sides of the block, with patches that override part of a side
// (the lateral inlets of a silo, an outlet slot). Scene keys: docs/fluid.md, "[fluid.boundaries]".
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grid/layout.hpp"
#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::fluid {

class Grid;

enum class BoundaryType { wall, inlet, outlet, symmetry, periodic };

struct BoundaryPatch {
  BoundaryType type = BoundaryType::wall;
  std::string name;                        // "x_min" or "patch 'hot_inlet'" for messages and ledgers
  std::array<double, 3> velocity_m_s{};    // wall: its tangential velocity; inlet: the gas velocity
  std::optional<double> temperature_K;     // wall: fixed temperature (absent: adiabatic); inlet: gas
  double vapour_mass_fraction = 0.0;       // inlet gas, or outlet backflow
  double pressure_Pa = 0.0;                // outlet static pressure (absolute)
  // inlet with a schedule: the normal velocity [m/s] is linear in time between the points and held
  // outside them (empty: the constant velocity_m_s); normal_axis and inward_sign place it
  std::vector<double> schedule_time_s;
  std::vector<double> schedule_normal_velocity_m_s;
  int normal_axis = 0;
  double inward_sign = 1.0;
  [[nodiscard]] bool scheduled() const { return !schedule_time_s.empty(); }
  /// The scheduled normal velocity (into the domain) at time t.
  [[nodiscard]] double scheduled_normal_velocity(double t) const;
};

/// Defaults that boundary tables fall back on.
struct BoundaryDefaults {
  double temperature_K = 293.15;
  double vapour_mass_fraction = 0.0;
  double pressure_Pa = 101325.0;
};

/// The registry of boundary types ([fluid.boundaries] side = { type = "..." }, and patches): each row
/// reads its keys into the patch. Listed by kiln-fluid --list-models.
struct BoundaryTypeEntry {
  std::string_view name;
  std::string_view reference;  // what the condition imposes
  BoundaryType type;
  std::string_view parameters;
  std::string_view example;  // one side of [fluid.boundaries]
  void (*read)(const Params& table, int side, const BoundaryDefaults& defaults, BoundaryPatch& patch);
};
std::span<const BoundaryTypeEntry> boundary_types();

/// Side numbering: side = 2 d + (0 at the min end, 1 at the max end) for direction d.
inline constexpr std::array<const char*, 6> side_names{"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

class Boundaries {
 public:
  Boundaries() = default;
  Boundaries(const Layout& layout, std::vector<BoundaryPatch> side_patches);

  /// Patch of the boundary face of cell (i, j, k) on `side` (the component normal to it is ignored).
  [[nodiscard]] const BoundaryPatch& at(int side, int i, int j, int k) const {
    const int d = side / 2;
    const std::array<int, 3> c{i, j, k};
    const int a = c[(d + 1) % 3];
    const int b = c[(d + 2) % 3];
    return patches_[static_cast<std::size_t>(face_patch_[side][static_cast<std::size_t>(a + extent_[side][0] * b)])];
  }
  /// The patch of a side when all its faces share one (fast path), else nullptr.
  [[nodiscard]] const BoundaryPatch* uniform(int side) const { return uniform_[side]; }
  [[nodiscard]] bool periodic(int d) const { return patches_[static_cast<std::size_t>(2 * d)].type == BoundaryType::periodic; }
  [[nodiscard]] std::array<bool, 3> periodic_directions() const { return {periodic(0), periodic(1), periodic(2)}; }
  [[nodiscard]] bool has(BoundaryType t) const;
  [[nodiscard]] const std::vector<BoundaryPatch>& patches() const { return patches_; }
  [[nodiscard]] bool has_schedules() const;
  /// Sets the velocity of every scheduled inlet to its value at time t; false when there are none.
  bool apply_schedules(double t);
  /// Assigns `patch` to the boundary faces of `side` whose centres `inside(x)` accepts; returns how many.
  template <class Inside>
  std::size_t add_patch(const Grid& grid, int side, BoundaryPatch patch, Inside&& inside);

 private:
  std::vector<BoundaryPatch> patches_;  // the six sides first, then the patches
  std::array<std::vector<int>, 6> face_patch_;
  std::array<std::array<int, 2>, 6> extent_{};
  std::array<const BoundaryPatch*, 6> uniform_{};
  void update_uniform();
};

/// Reads [fluid.boundaries] (x_min ... z_max) and its [[fluid.boundaries.patch]] blocks.
Boundaries read_boundaries(const Params& fluid, const Layout& layout, const BoundaryDefaults& defaults);
/// Adds the patches once the grid exists (their regions are given in metres); refuses a patch that
/// covers no face, and inlets without an outlet.
void read_boundary_patches(const Params& fluid, const Grid& grid, const BoundaryDefaults& defaults,
                           Boundaries& boundaries);

}  // namespace kiln::fluid
