#include "contact_heat/static_bed.hpp"

#include <algorithm>
#include <stdexcept>

namespace kiln::particles::contact_heat {

StaticBed::StaticBed(std::span<const dem::Vec3> positions, std::span<const double> radius_m,
                     const dem::Domain& domain, const ContactHeatModel& model)
    : model_(model), domain_(domain) {
  if (positions.size() != radius_m.size()) throw std::invalid_argument("StaticBed: positions and radii differ in number");
  double r_max = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    dem::Vec3 x = positions[i];
    for (int d = 0; d < 3; ++d) {  // periodic directions: into the box, as the DEM keeps them
      if (!domain_.periodic[static_cast<std::size_t>(d)]) continue;
      double& c = d == 0 ? x.x : (d == 1 ? x.y : x.z);
      c = domain_.wrap(c, d);
    }
    p_.append(x, {}, {}, radius_m[i], 1.0, 0.0, static_cast<std::int64_t>(i), static_cast<std::int32_t>(i));
    r_max = std::max(r_max, radius_m[i]);
  }
  const double reach = model.pair_reach_m(r_max);
  dem::CellGrid grid;
  p_.permute(grid.sort(p_, domain_, 2.0 * r_max + reach));
  grid.build_pairs(p_, domain_, reach, pairs_);
  no_walls_.offset.assign(p_.size() + 1, 0);
  slot_heat_W_.assign(p_.size(), 0.0);
}

double StaticBed::heat_W(std::span<const double> temperature_K, std::vector<double>& heat_W,
                         std::span<const double> gas_temperature_K) {
  const std::size_t n = p_.size();
  for (std::size_t s = 0; s < n; ++s) p_.temperature[s] = temperature_K[static_cast<std::size_t>(p_.ext[s])];
  slot_gas_K_.resize(gas_temperature_K.empty() ? 0 : n);
  for (std::size_t s = 0; s < slot_gas_K_.size(); ++s) slot_gas_K_[s] = gas_temperature_K[static_cast<std::size_t>(p_.ext[s])];
  std::fill(slot_heat_W_.begin(), slot_heat_W_.end(), 0.0);
  double gross_W = 0;
  const HeatContacts contacts{p_, pairs_, domain_, no_walls_, no_wall_geometry_, {}, 0.0, slot_gas_K_};
  HeatRates rates{slot_heat_W_, no_wall_heat_W_, gross_W};
  model_.pair_heat(contacts, rates);
  heat_W.assign(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) heat_W[static_cast<std::size_t>(p_.ext[s])] = slot_heat_W_[s];
  return gross_W;
}

}  // namespace kiln::particles::contact_heat
