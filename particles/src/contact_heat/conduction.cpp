#include "contact_heat/conduction.hpp"

#include <cmath>
#include <stdexcept>

namespace kiln::particles::contact_heat {

namespace {

// Calls f(owner, partner, pair index, centre distance) for every overlapping listed pair.
template <class F>
void for_each_touching_pair(const dem::ParticleArrays& p, const dem::PairList& L, const dem::Domain& domain, F&& f) {
  for (std::size_t i = 0; i < L.owners(); ++i) {
    for (std::int32_t k = L.offset[i]; k < L.offset[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(L.partner[kk]);
      dem::Vec3 d = p.position(i) - p.position(j);
      if (L.image[kk] != dem::Domain::no_image) d -= domain.image_shift(L.image[kk]);
      const double r = dem::norm(d);
      if (r < p.radius[i] + p.radius[j]) f(i, j, kk, r);
    }
  }
}

// Calls f(slot, contact, wall, wall_thermal) for every touching particle-wall contact whose wall
// has a temperature.
template <class F>
void for_each_hot_wall_contact(const HeatContacts& c, F&& f) {
  const auto& W = c.walls;
  for (std::size_t s = 0; s + 1 < W.offset.size(); ++s) {
    for (std::int32_t k = W.offset[s]; k < W.offset[s + 1]; ++k) {
      const auto cc = static_cast<std::size_t>(k);
      const auto w = static_cast<std::size_t>(W.wall[cc]);
      const auto& th = *c.wall_thermal[w];
      if (th.temperature_K && c.wall_geometry[cc].touching) f(s, cc, w, th);
    }
  }
}

}  // namespace

Chaudhuri::Chaudhuri(const Params& p, bool pairs) : pairs_(pairs) {
  if (p.has("youngs_modulus_Pa")) youngs_ = p.number("youngs_modulus_Pa", Range::positive());
  if (p.has("poisson_ratio")) poisson_ = p.number("poisson_ratio", Range::right_open(-1, 0.5));
}

void Chaudhuri::configure(const HeatMaterial& m) {
  material_ = m;
  if (material_.pair_modulus_Pa <= 0 || material_.wall_modulus_Pa <= 0) {
    if (!youngs_ || !poisson_)
      throw std::invalid_argument("[contact_heat] chaudhuri needs elastic moduli: the contact model has none, so "
                                  "give youngs_modulus_Pa and poisson_ratio in [contact_heat]");
    const double e = 1.0 / (2.0 * (1.0 - *poisson_ * *poisson_) / *youngs_);
    material_.pair_modulus_Pa = e;
    material_.wall_modulus_Pa = e;
  }
  if (material_.conductivity_W_per_mK <= 0)
    throw std::invalid_argument("[contact_heat] chaudhuri needs [material] solid_conductivity_W_per_mK > 0");
}

void Chaudhuri::pair_heat(const HeatContacts& c, HeatRates& out) const {
  if (!pairs_) return;
  const auto& p = c.p;
  const auto& L = c.pairs;
  const double k = material_.conductivity_W_per_mK;
  for_each_touching_pair(p, L, c.domain, [&](std::size_t i, std::size_t j, std::size_t kk, double) {
    const double fn = L.normal_force[kk];
    if (fn <= 0) return;
    const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    const double q = chaudhuri_conductance(k, k, hertz_contact_radius(fn, r_eff, material_.pair_modulus_Pa)) *
                     (p.temperature[j] - p.temperature[i]);
    book_pair(out, i, j, q);
  });
}

void Chaudhuri::wall_heat(const HeatContacts& c, HeatRates& out) const {
  const double k = material_.conductivity_W_per_mK;
  for_each_hot_wall_contact(c, [&](std::size_t s, std::size_t cc, std::size_t w, const walls::WallThermal& th) {
    const double fn = c.walls.normal_force[cc];
    if (fn <= 0) return;
    const double kw = th.conductivity_W_per_mK > 0 ? th.conductivity_W_per_mK : k;
    const double a = hertz_contact_radius(fn, c.p.radius[s], material_.wall_modulus_Pa);
    book_wall(out, s, w, chaudhuri_conductance(k, kw, a) * (*th.temperature_K - c.p.temperature[s]));
  });
}

SunChen::SunChen(const Params&) {}

void SunChen::pair_heat(const HeatContacts& c, HeatRates& out) const {
  const auto& p = c.p;
  const double dt = c.dt;
  const double eff = std::sqrt(material_.density_kg_per_m3 * material_.heat_capacity_J_per_kgK *
                               material_.conductivity_W_per_mK);
  for_each_touching_pair(p, c.pairs, c.domain, [&](std::size_t i, std::size_t j, std::size_t, double r) {
    const double rc = lens_radius(p.radius[i], p.radius[j], r);
    const double q = sun_chen_heat_J(p.temperature[i], p.temperature[j], rc, dt, eff, eff) / dt;
    book_pair(out, i, j, q);
  });
}

void SunChen::wall_heat(const HeatContacts& c, HeatRates& out) const {
  const auto& p = c.p;
  const double dt = c.dt;
  const double eff = std::sqrt(material_.density_kg_per_m3 * material_.heat_capacity_J_per_kgK *
                               material_.conductivity_W_per_mK);
  for_each_hot_wall_contact(c, [&](std::size_t s, std::size_t cc, std::size_t w, const walls::WallThermal& th) {
    const auto& g = c.wall_geometry[cc];
    if (g.distance >= p.radius[s]) return;
    const double eff_w = std::sqrt(th.density_kg_per_m3 * th.heat_capacity_J_per_kgK * th.conductivity_W_per_mK);
    if (eff_w <= 0) return;  // a wall without thermal properties conducts nothing
    const double rc = plane_cut_radius(p.radius[s], p.radius[s] - g.distance);
    book_wall(out, s, w, sun_chen_heat_J(p.temperature[s], *th.temperature_K, rc, dt, eff, eff_w) / dt);
  });
}

std::unique_ptr<ContactHeatModel> make_wall_conduction(const Params& p) { return std::make_unique<Chaudhuri>(p, false); }

}  // namespace kiln::particles::contact_heat
