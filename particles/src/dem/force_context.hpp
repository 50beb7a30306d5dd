#pragma once
// What one step's force loops receive: the particle arrays, the lists and the per-thread buffers
// that keep the force sums deterministic for a fixed thread count.
#include <vector>

#include "dem/domain.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particle_arrays.hpp"

namespace kiln::particles::dem {

/// Per-thread force and torque accumulators. Thread 0 adds straight into the particle arrays; thread
/// t > 0 into its own buffer, which is then added in thread order over the slots it touched. No
/// atomics, so each sum has a fixed order for a fixed thread count.
struct ForceBuffers {
  struct Buffer {
    std::vector<double> fx, fy, fz, tx, ty, tz;
    std::int64_t lo = 0, hi = -1;  // slots written in the last loop (inclusive)
  };
  int threads = 1;
  std::vector<Buffer> extra;  // threads - 1 buffers
  /// Owner ranges of each thread, balanced by pair count, set by the last pair loop.
  std::vector<std::int64_t> split;

  void resize(int thread_count, std::size_t slots);
};

/// Where a sphere touches one wall element, as the wall computes it.
struct WallContactPoint {
  Vec3 normal;          // unit vector from the wall surface towards the particle centre
  double distance = 0;  // centre-to-surface distance [m]
  Vec3 wall_velocity;   // velocity of the wall surface at the contact point [m/s]
  Vec3 wall_omega;      // angular velocity of the wall [rad/s] (for rolling resistance)
  bool touching = false;
};

struct PairContext {
  ParticleArrays& p;
  PairList& pairs;
  const Domain& domain;
  ForceBuffers& buffers;
  double dt;
};

struct WallContext {
  ParticleArrays& p;
  WallList& walls;
  const std::vector<WallContactPoint>& geometry;  // one per wall candidate of this step
  double dt;
};

}  // namespace kiln::particles::dem
