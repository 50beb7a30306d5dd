#pragma once
// Contact heat of particles held at fixed positions (a coupled run's [particles] bed without
// [dem], e.g. cases/coke_silo): the neighbour list is built once, with the model's reach
// (pair_reach_m) and no skin, since nothing moves; each call evaluates the model on it at the
// temperatures given. Only models that need no contact force qualify (static_positions_allowed).
#include <span>
#include <vector>

#include "contact_heat/contact_heat_model.hpp"
#include "core/neighbour_list.hpp"

namespace kiln::particles::contact_heat {

class StaticBed {
 public:
  /// `model` must outlive the bed. Positions and radii in particle order.
  StaticBed(std::span<const dem::Vec3> positions, std::span<const double> radius_m, const dem::Domain& domain,
            const ContactHeatModel& model);
  /// Heat rate [W] into each particle (particle order) at temperatures `temperature_K` (particle
  /// order); returns the sum of |q| over the pairs (what the books' round-off scales with).
  /// `gas_temperature_K` (particle order, or empty): the gas each particle sees, for the gas conductivity.
  double heat_W(std::span<const double> temperature_K, std::vector<double>& heat_W,
                std::span<const double> gas_temperature_K = {});
  [[nodiscard]] std::size_t listed_pairs() const noexcept { return pairs_.size(); }

 private:
  const ContactHeatModel& model_;
  dem::Domain domain_;
  dem::ParticleArrays p_;              // sorted by cell; p_.ext maps slot -> particle index
  dem::PairList pairs_;
  dem::WallList no_walls_;
  std::vector<dem::WallContactPoint> no_wall_geometry_;
  std::vector<double> slot_heat_W_, no_wall_heat_W_, slot_gas_K_;
};

}  // namespace kiln::particles::contact_heat
