#pragma once
// Where particles sit among the fluid's cells, and with which weights their volume, drag and heat
// go to the cells and the gas comes back to them (one set of weights for both directions, so the
// mapping and the interpolation are adjoint and every exchanged quantity is conserved exactly).
//
// Cartesian block (PROTOCOL.md section 6): trilinear cloud-in-cell weights on the cell centres
// (Hockney & Eastwood 1988, section 5-3): continuous in the particle position, so a particle
// crossing a cell face changes the cell fractions continuously, and linear gas fields are
// interpolated exactly between the outermost centres. Beyond them the weights are clamped onto the
// boundary cells; solid cells get nothing (the fluid cells' weights are renormalised; a particle
// with only solid neighbours goes to the nearest fluid cell).
//
// Cloud of centroids and volumes: a compact kernel W(r) = (1 - (r/R)^2)^2 times the cell volume,
// R = kernel_width x (volume of the nearest cell)^(1/3), over the centroids found through a uniform
// hash grid; at most `cloud_neighbours` cells, the nearest centroid always included.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "kiln/bridge/cells.hpp"

namespace kiln::particles::coupling {

using dem::Vec3;

/// Per-particle loops of the coupling sub-step run on the OpenMP threads above this many particles
/// (below it, starting the threads costs more than the loop).
inline constexpr std::ptrdiff_t parallel_min_particles = 2048;

/// Per-particle weights with a fixed number of slots per particle (unused slots have weight 0).
struct WeightTable {
  std::size_t stride = 0;
  std::vector<std::uint32_t> cell;  // particles x stride
  std::vector<double> weight;       // particles x stride, each particle's row sums to 1
  [[nodiscard]] std::size_t particles() const noexcept { return stride ? weight.size() / stride : 0; }
  void resize(std::size_t n, std::size_t s) {
    stride = s;
    cell.assign(n * s, 0);
    weight.assign(n * s, 0.0);
  }
  /// sum_k w_ik field[c_ik * comps + comp] for particle i.
  [[nodiscard]] double interpolate(std::size_t i, std::span<const double> field, std::size_t comps = 1,
                                   std::size_t comp = 0) const {
    double v = 0;
    for (std::size_t k = i * stride; k < (i + 1) * stride; ++k) v += weight[k] * field[cell[k] * comps + comp];
    return v;
  }
  /// field[c_ik * comps + comp] += w_ik q for particle i.
  void deposit(std::size_t i, double q, std::span<double> field, std::size_t comps = 1, std::size_t comp = 0) const {
    for (std::size_t k = i * stride; k < (i + 1) * stride; ++k) field[cell[k] * comps + comp] += weight[k] * q;
  }
};

class CellLocator {
 public:
  virtual ~CellLocator() = default;
  [[nodiscard]] virtual std::size_t cells() const noexcept = 0;
  /// Total volume of cell c [m3] (gas and particles together).
  [[nodiscard]] virtual double volume(std::size_t c) const = 0;
  [[nodiscard]] virtual bool solid(std::size_t c) const = 0;
  /// Slots per particle in a WeightTable.
  [[nodiscard]] virtual std::size_t stride() const noexcept = 0;
  /// Weights of every position (one virtual call per batch); resizes `out`.
  virtual void weights(std::span<const Vec3> positions, WeightTable& out) const = 0;
  /// The fluid cell nearest to x (the cell holding it for a block).
  [[nodiscard]] virtual std::size_t cell_of(const Vec3& x) const = 0;
  /// Positions outside the announced cells seen so far (clamped onto the boundary cells).
  [[nodiscard]] std::size_t outside_count() const noexcept { return outside_; }

 protected:
  mutable std::size_t outside_ = 0;
};

struct LocatorSettings {
  double kernel_width = 1.5;         // cloud: R in units of the nearest cell's size
  std::size_t cloud_neighbours = 32;  // cloud: slots per particle
};

[[nodiscard]] std::unique_ptr<CellLocator> make_locator(const bridge::CellLayout& cells, LocatorSettings settings = {});

}  // namespace kiln::particles::coupling
