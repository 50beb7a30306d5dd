#include "contact_heat/gas_gap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kiln/properties/air.hpp"

namespace kiln::particles::contact_heat {

double lens_disc_radius2(double r1, double r2, double d, double lens_ratio) {
  const double big = std::max(r1, r2), small = std::min(r1, r2);
  const double lens = (1.0 + lens_ratio) * big;
  if (d >= lens + small || d <= 0) return 0.0;
  const double d_touch = std::max(d, big + small);  // an overlap counts as touching
  const double x = (lens * lens - small * small + d_touch * d_touch) / (2.0 * d_touch);
  return std::max(lens * lens - x * x, 0.0);
}

double lens_disc_radius2_wall(double r, double distance, double lens_ratio) {
  const double lens = (1.0 + lens_ratio) * r;
  if (distance >= lens || distance <= 0) return 0.0;
  const double d_touch = std::max(distance, r);
  return lens * lens - d_touch * d_touch;
}

double gas_gap_conductance(double r_eff, double gap, double ro2, double k_gas, double k_solid, double min_gap) {
  if (ro2 <= 0) return 0.0;
  const double kappa = k_solid / k_gas;
  const double g0 = std::max(gap, min_gap) + 2.0 * r_eff / (kappa * kappa);
  return 2.0 * M_PI * r_eff * k_gas * std::log1p(ro2 / (2.0 * r_eff * g0));
}

double GasConductivity::at(double t1_K, double t2_K) const {
  return constant_W_per_mK ? *constant_W_per_mK : air::conductivity(0.5 * (t1_K + t2_K));
}

GasGap::GasGap(const Params& p) {
  if (p.has("gas_conductivity_W_per_mK"))
    gas_.constant_W_per_mK = p.number("gas_conductivity_W_per_mK", Range::left_open(0.0, 1e3));
  lens_ratio_ = p.number_or("lens_ratio", lens_ratio_, Range::left_open(0.0, 1.0));
  min_gap_m_ = p.number_or("min_gap_m", min_gap_m_, Range::closed(0.0, 1e-3));
  const std::string solid = p.choice_or("solid_contact", "none", {"none", "chaudhuri"});
  if (solid == "chaudhuri") solid_ = std::make_unique<Chaudhuri>(p);
}

void GasGap::configure(const HeatMaterial& m) {
  material_ = m;
  if (material_.conductivity_W_per_mK <= 0)
    throw std::invalid_argument("[contact_heat] gas_gap needs [material] solid_conductivity_W_per_mK > 0");
  if (solid_) solid_->configure(m);
}

void GasGap::pair_heat(const HeatContacts& c, HeatRates& out) const {
  if (solid_) solid_->pair_heat(c, out);
  const auto& p = c.p;
  const auto& L = c.pairs;
  const double ks = material_.conductivity_W_per_mK;
  for (std::size_t i = 0; i < L.owners(); ++i) {
    for (std::int32_t k = L.offset[i]; k < L.offset[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(L.partner[kk]);
      dem::Vec3 d = p.position(i) - p.position(j);
      if (L.image[kk] != dem::Domain::no_image) d -= c.domain.image_shift(L.image[kk]);
      const double r = dem::norm(d), ri = p.radius[i], rj = p.radius[j];
      const double ro2 = lens_disc_radius2(ri, rj, r, lens_ratio_);
      if (ro2 <= 0) continue;
      const double ti = p.temperature[i], tj = p.temperature[j];
      const double kg = c.gas_temperature_K.empty() ? gas_.at(ti, tj)
                                                    : gas_.at(c.gas_temperature_K[i], c.gas_temperature_K[j]);
      const double g = gas_gap_conductance(ri * rj / (ri + rj), r - ri - rj, ro2, kg, ks, min_gap_m_);
      book_pair(out, i, j, g * (tj - ti));
    }
  }
}

void GasGap::wall_heat(const HeatContacts& c, HeatRates& out) const {
  if (solid_) solid_->wall_heat(c, out);
  const auto& W = c.walls;
  const double ks = material_.conductivity_W_per_mK;
  for (std::size_t s = 0; s + 1 < W.offset.size(); ++s) {
    // One gas lens per particle and wall, at the wall's nearest listed element (a mesh lists the
    // triangles around a point, a box its faces: each would otherwise count the same gap again).
    for (std::int32_t k = W.offset[s]; k < W.offset[s + 1];) {
      const auto w = W.wall[static_cast<std::size_t>(k)];
      std::int32_t nearest = -1;
      for (; k < W.offset[s + 1] && W.wall[static_cast<std::size_t>(k)] == w; ++k) {
        const double dist = c.wall_geometry[static_cast<std::size_t>(k)].distance;
        if (dist > 0 && (nearest < 0 || dist < c.wall_geometry[static_cast<std::size_t>(nearest)].distance)) nearest = k;
      }
      const auto& th = *c.wall_thermal[static_cast<std::size_t>(w)];
      if (nearest < 0 || !th.temperature_K) continue;
      const double r = c.p.radius[s], dist = c.wall_geometry[static_cast<std::size_t>(nearest)].distance;
      const double ro2 = lens_disc_radius2_wall(r, dist, lens_ratio_);
      if (ro2 <= 0) continue;
      const double kw = th.conductivity_W_per_mK > 0 ? th.conductivity_W_per_mK : ks;
      const double k_solid = 2.0 * ks * kw / (ks + kw);  // the two solids in series
      const double t = c.p.temperature[s];
      const double g = gas_gap_conductance(r, dist - r, ro2, gas_.at(t, *th.temperature_K), k_solid, min_gap_m_);
      book_wall(out, s, static_cast<std::size_t>(w), g * (*th.temperature_K - t));
    }
  }
}

}  // namespace kiln::particles::contact_heat
