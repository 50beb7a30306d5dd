#pragma once
// Linked cells plus Verlet lists with a skin (Allen & Tildesley, "Computer Simulation of Liquids",
// 2nd ed. 2017, sec. 5.3-5.4).
//
// At a rebuild the slots are sorted by cell (counting sort, stable), so each cell's particles are
// contiguous and a pair loop walks memory nearly in order. Every pair closer than r_i + r_j + skin
// is listed once (a half list over the 13 forward neighbour cells). The list stays valid while no
// particle has moved more than skin/2 since the rebuild. Contact history (tangential springs,
// Walton's loading state) lives beside each pair and is carried into the new list at a rebuild.
#include <array>
#include <cstdint>
#include <vector>

#include "core/domain.hpp"
#include "core/particle_arrays.hpp"

namespace kiln::particles::dem {

/// Half list of particle pairs in CSR form over owner slots, with per-pair history.
struct PairList {
  Array<std::int32_t> offset{0};  // owner s has pairs [offset[s], offset[s+1])
  Array<std::int32_t> partner;
  Array<std::uint8_t> image;      // periodic image of the partner (Domain::image_code)
  /// `stride` doubles per pair. The first three are the tangential spring of the owner relative to
  /// the partner (a vector that changes sign when the pair is seen from the other side).
  Array<double> history;
  /// Elastic normal force of each pair in this step [N]; filled only when contact heat needs it.
  Array<double> normal_force;
  bool keep_normal_force = false;
  /// Liquid volume of each pair's bridge [m3] (0: none); only with cohesion (`keep_bridges`).
  Array<double> bridge;
  bool keep_bridges = false;
  int stride = 3;

  [[nodiscard]] std::size_t size() const noexcept { return partner.size(); }
  [[nodiscard]] std::size_t owners() const noexcept { return offset.size() - 1; }
};

/// Candidate particle-wall contacts (elements of walls within reach), CSR over slots, with history.
struct WallList {
  Array<std::int32_t> offset{0};
  Array<std::int16_t> wall;
  Array<std::int32_t> element;
  Array<double> history;
  Array<double> normal_force;  // elastic normal force of each contact in this step [N]
  bool keep_normal_force = false;
  Array<double> bridge;  // liquid volume of each candidate's bridge [m3] (0: none), with cohesion only
  bool keep_bridges = false;
  int stride = 3;

  [[nodiscard]] std::size_t size() const noexcept { return wall.size(); }
};

/// Most cells per particle the grid may have (it is coarsened along its longest direction above).
inline constexpr double cells_per_particle_cap = 32.0;

/// The cell grid of the last rebuild.
class CellGrid {
 public:
  /// Bins the particles into cells of at least `min_cell` (periodic directions: the domain box;
  /// others: the particles' extent) and returns the stable cell order (new slot -> old slot).
  /// Throws std::invalid_argument when a periodic length holds fewer than three cells.
  std::vector<std::int32_t> sort(const ParticleArrays& p, const Domain& domain, double min_cell);
  /// Lists every pair with centre distance below r_i + r_j + skin; `p` is in the sorted order.
  void build_pairs(const ParticleArrays& p, const Domain& domain, double skin, PairList& out) const;

  [[nodiscard]] std::size_t cells() const noexcept { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
  /// Cells along x, y and z of the last sort.
  [[nodiscard]] const std::array<int, 3>& counts() const noexcept { return n_; }

 private:
  [[nodiscard]] std::int64_t cell_of(double x, double y, double z) const noexcept;

  std::array<int, 3> n_{1, 1, 1};
  Vec3 origin_;
  std::array<double, 3> inv_size_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  std::array<int, 3> axis_{0, 1, 2};  // physical axis of each cell-index position, fastest first
  std::vector<std::int32_t> cell_start_;  // sorted slots of cell c: [cell_start[c], cell_start[c+1])
};

/// Copies the history of every pair that was listed before (found through `old_of_new`: new slot ->
/// slot in `old`, or -1 for a particle that is new since then) into `fresh`.
void carry_pair_history(const PairList& old, const std::vector<std::int32_t>& old_of_new, PairList& fresh);
/// The same for wall contacts, matched by (wall, element).
void carry_wall_history(const WallList& old, const std::vector<std::int32_t>& old_of_new, WallList& fresh);

}  // namespace kiln::particles::dem
