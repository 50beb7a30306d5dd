#pragma once
// What one step's force loops receive: the particle arrays, the lists and the per-thread buffers
// that keep the force sums deterministic for a fixed thread count.
#include <vector>

#include "core/domain.hpp"
#include "core/neighbour_list.hpp"
#include "core/particle_arrays.hpp"

namespace kiln::particles::dem {

/// Force and torque accumulators of the owner ranges of the pair loop. Range 0 adds straight into the
/// particle arrays, range q > 0 into buffer q-1, which is then added in range order over the slots
/// it touched. No atomics, so each sum has a fixed order for a fixed thread count.
struct ForceBuffers {
  struct Buffer {
    Array<double> fx, fy, fz, tx, ty, tz;
    std::int64_t lo = 0, hi = -1;  // slots written in the last loop (inclusive)
  };
  int threads = 1;
  std::vector<Buffer> extra;  // threads - 1 buffers
  /// Owner ranges [split[q], split[q+1]), balanced by pair count at each rebuild.
  std::vector<std::int64_t> split;

  void resize(int thread_count, std::size_t slots);
  /// Splits the owners of `pairs` into `threads` ranges of about equal pair count.
  void balance(const PairList& pairs);
  /// Adds the buffers into the arrays for slots [s0, s1) and clears them there.
  void reduce(ParticleArrays& p, std::int64_t s0, std::int64_t s1);
};

/// Where a sphere touches one wall element, as the wall computes it.
struct WallContactPoint {
  Vec3 normal;          // unit vector from the wall surface towards the particle centre
  double distance = 0;  // centre-to-surface distance [m]
  Vec3 wall_velocity;   // velocity of the wall surface at the contact point [m/s]
  Vec3 wall_omega;      // angular velocity of the wall [rad/s] (for rolling resistance)
  bool touching = false;
};

/// One listed pair as the contact loop hands it to a PairForceHook.
struct HookedPair {
  std::size_t i, j, k;  // owner slot, partner slot, pair index
  Vec3 n;               // unit vector from j to i
  double distance;      // centre distance [m]
  Vec3 vc;              // velocity of i relative to j at the contact point [m/s]
  int range;            // owner range of the loop (ForceBuffers::split), for per-range state
};

/// Forces that another model adds to listed pairs inside the contact loop (cohesion's liquid
/// bridges), so that they share its geometry, memory traffic and threads: called for every touching
/// pair and for every separated pair that holds a bridge (PairList::bridge > 0).
class PairForceHook {
 public:
  virtual ~PairForceHook() = default;
  /// Force on particle i (the opposite acts on j) at the contact point [N].
  virtual Vec3 pair_force(const ParticleArrays& p, PairList& pairs, const HookedPair& pair) const = 0;
};

struct PairContext {
  ParticleArrays& p;
  PairList& pairs;
  const Domain& domain;
  ForceBuffers& buffers;
  double dt;
  const PairForceHook* hook = nullptr;  // null: contact forces only
};

struct WallContext {
  ParticleArrays& p;
  WallList& walls;
  const std::vector<WallContactPoint>& geometry;  // one per wall candidate of this step
  double dt;
};

}  // namespace kiln::particles::dem
