#include "dem/dem_system.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <omp.h>
#include <utility>

namespace kiln::particles::dem {

namespace {

// Calls f(owner, partner, pair index, squared centre distance) for every listed pair.
template <class F>
void for_each_listed_pair(const ParticleArrays& p, const PairList& pairs, const Domain& domain, F&& f) {
  for (std::size_t i = 0; i < pairs.owners(); ++i)
    for (std::int32_t k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(pairs.partner[kk]);
      Vec3 d = p.position(i) - p.position(j);
      if (pairs.image[kk] != Domain::no_image) d -= domain.image_shift(pairs.image[kk]);
      f(i, j, kk, dot(d, d));
    }
}

}  // namespace

DemSystem::DemSystem(DemSettings settings, std::unique_ptr<contact::ContactModel> contact,
                     std::vector<std::unique_ptr<walls::Wall>> walls,
                     std::unique_ptr<contact_heat::ContactHeatModel> heat)
    : settings_(std::move(settings)), contact_(std::move(contact)), walls_(std::move(walls)), heat_(std::move(heat)) {
  const int stride = contact_->history_stride();
  for (auto* l : {&pairs_, &old_pairs_}) l->stride = stride;
  for (auto* l : {&wall_list_, &old_wall_list_}) l->stride = stride;
  const bool fn = heat_ && heat_->needs_normal_force();
  pairs_.keep_normal_force = old_pairs_.keep_normal_force = fn;
  wall_list_.keep_normal_force = old_wall_list_.keep_normal_force = fn;
  for (const auto& w : walls_) wall_thermal_.push_back(&w->thermal);
  wall_heat_W_.assign(walls_.size(), 0.0);
  wall_heat_out_J_.assign(walls_.size(), 0.0);
  threads_ = std::max(1, omp_get_max_threads());
}

DemSystem::~DemSystem() = default;
DemSystem::DemSystem(DemSystem&&) noexcept = default;
DemSystem& DemSystem::operator=(DemSystem&&) noexcept = default;

void DemSystem::set_cohesion(std::unique_ptr<cohesion::CohesionModel> model) {
  cohesion_ = std::move(model);
  const bool on = cohesion_ != nullptr;
  for (auto* l : {&pairs_, &old_pairs_}) l->keep_bridges = on;
  for (auto* l : {&wall_list_, &old_wall_list_}) l->keep_bridges = on;
  p_.liquid = on && cohesion_->liquid().from_surface_water;
  p_.surface_water_kg.assign(p_.liquid ? p_.size() : 0, 0.0);
  p_.bridges.assign(p_.liquid ? p_.size() : 0, 0);
  needs_rebuild_ = true;
}

void DemSystem::set_surface_water(std::size_t i, double kg) {
  p_.surface_water_kg[slot(i)] = kg;
  if (kg > reach_water_kg_) needs_rebuild_ = true;  // its bridges may reach beyond the lists
}

double DemSystem::bridge_liquid_kg() const {
  if (!cohesion_) return 0.0;
  double v = 0;
  for (double b : pairs_.bridge) v += b;
  for (double b : wall_list_.bridge) v += b;
  return v * cohesion_->liquid().density_kg_per_m3;
}

double DemSystem::list_reach_m(double r_max) {
  if (!cohesion_) return 0.0;
  reach_water_kg_ = 0;
  for (double w : p_.surface_water_kg) reach_water_kg_ = std::max(reach_water_kg_, w);
  return cohesion_->max_rupture_distance_m(r_max, reach_water_kg_);
}

void DemSystem::set_threads(int threads) {
  threads_ = std::max(1, threads);
  omp_set_num_threads(threads_);
  buffers_.resize(threads_, p_.size());
}

std::size_t DemSystem::add(const NewParticle& n) {
  const auto ext = static_cast<std::int32_t>(size());
  p_.append(n.position, n.velocity, n.omega, n.radius_m, n.mass_kg, n.temperature_K, next_id_++, ext);
  slot_of_ext_.push_back(static_cast<std::int32_t>(p_.size() - 1));
  build_slot_.push_back(-1);
  for (auto* v : {&x0_, &y0_, &z0_}) v->push_back(0.0);
  needs_rebuild_ = true;
  return static_cast<std::size_t>(ext);
}

void DemSystem::swap_remove(std::size_t i) {
  const std::size_t last_ext = size() - 1;
  const auto s = static_cast<std::size_t>(slot_of_ext_[i]);
  if (i != last_ext) {  // the last external particle takes index i
    const auto s2 = static_cast<std::size_t>(slot_of_ext_[last_ext]);
    p_.ext[s2] = static_cast<std::int32_t>(i);
    slot_of_ext_[i] = static_cast<std::int32_t>(s2);
  }
  slot_of_ext_.pop_back();
  const std::size_t last = p_.size() - 1;  // the last slot moves into slot s
  if (s != last) {
    slot_of_ext_[static_cast<std::size_t>(p_.ext[last])] = static_cast<std::int32_t>(s);
    build_slot_[s] = build_slot_[last];
    x0_[s] = x0_[last]; y0_[s] = y0_[last]; z0_[s] = z0_[last];
  }
  p_.swap_remove(s);
  build_slot_.pop_back();
  for (auto* v : {&x0_, &y0_, &z0_}) v->pop_back();
  needs_rebuild_ = true;
}

Vec3 DemSystem::force(std::size_t i) const {
  const std::size_t s = slot(i);
  return {p_.fx[s], p_.fy[s], p_.fz[s]};
}

void DemSystem::set_position(std::size_t i, const Vec3& x) {
  const std::size_t s = slot(i);
  p_.x[s] = x.x; p_.y[s] = x.y; p_.z[s] = x.z;
  needs_rebuild_ = true;
}
void DemSystem::set_velocity(std::size_t i, const Vec3& v) {
  const std::size_t s = slot(i);
  p_.vx[s] = v.x; p_.vy[s] = v.y; p_.vz[s] = v.z;
}
void DemSystem::set_omega(std::size_t i, const Vec3& w) {
  const std::size_t s = slot(i);
  p_.wx[s] = w.x; p_.wy[s] = w.y; p_.wz[s] = w.z;
}
void DemSystem::set_mass_radius(std::size_t i, double mass_kg, double radius_m) {
  const std::size_t s = slot(i);
  if (radius_m > p_.radius[s]) needs_rebuild_ = true;  // a grown particle may reach unlisted partners
  p_.set_mass_radius(s, mass_kg, radius_m);
}
void DemSystem::set_external_force(std::size_t i, const Vec3& f) {
  const std::size_t s = slot(i);
  p_.ex[s] = f.x; p_.ey[s] = f.y; p_.ez[s] = f.z;
}
void DemSystem::set_temperature(std::size_t i, double temperature_K) {
  p_.temperature[slot(i)] = temperature_K;
  temperatures_set_ = true;
}

void DemSystem::freeze() {
  frozen_ = true;
  refresh_frozen_contacts();
}

// The contacts (lists, wall geometry, normal forces) of particles that do not move, found afresh
// when the population changed (an insertion or outlet while frozen) or was never evaluated.
void DemSystem::refresh_frozen_contacts() {
  if (!forces_ready_ || needs_rebuild_) {
    const Vec3 g = settings_.gravity;
    rebuild();
    for (std::size_t s = 0; s < p_.size(); ++s) reset_force(s, g);
    force_pass(false);
    forces_ready_ = true;
  }
  for (auto* v : {&p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz}) std::fill(v->begin(), v->end(), 0.0);
}

void DemSystem::step() {
  const double dt = settings_.time_step_s, h = 0.5 * dt;
  if (frozen_) {
    refresh_frozen_contacts();
    time_ += dt;
    ++steps_;
    if (heat_) heat_pass();
    return;
  }
  const Vec3 g = settings_.gravity;
  if (!forces_ready_) {
    rebuild();
    const auto n0 = static_cast<std::int64_t>(p_.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::int64_t s = 0; s < n0; ++s) reset_force(static_cast<std::size_t>(s), g);
    force_pass(false);
    forces_ready_ = true;
  }
  const auto n = static_cast<std::int64_t>(p_.size());
  double max_d2 = 0;
  // Velocity Verlet: half kick and drift in one pass, with the largest displacement since the
  // rebuild; the forces just used are reset to gravity plus the external force.
#pragma omp parallel for schedule(static) reduction(max : max_d2) num_threads(threads_)
  for (std::int64_t s = 0; s < n; ++s) {
    const double im = p_.inv_mass[s], ii = p_.inv_inertia[s];
    p_.vx[s] += h * p_.fx[s] * im; p_.vy[s] += h * p_.fy[s] * im; p_.vz[s] += h * p_.fz[s] * im;
    p_.wx[s] += h * p_.tx[s] * ii; p_.wy[s] += h * p_.ty[s] * ii; p_.wz[s] += h * p_.tz[s] * ii;
    p_.x[s] += dt * p_.vx[s]; p_.y[s] += dt * p_.vy[s]; p_.z[s] += dt * p_.vz[s];
    const double dx = p_.x[s] - x0_[s], dy = p_.y[s] - y0_[s], dz = p_.z[s] - z0_[s];
    max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
    reset_force(static_cast<std::size_t>(s), g);
  }
  time_ += dt;
  ++steps_;
  for (auto& w : walls_) w->move_to(time_);
  if (needs_rebuild_ || 4.0 * max_d2 > skin_ * skin_) rebuild();
  force_pass(true);
}

void DemSystem::reset_force(std::size_t s, const Vec3& g) {
  const double m = p_.mass[s];
  p_.fx[s] = m * g.x + p_.ex[s]; p_.fy[s] = m * g.y + p_.ey[s]; p_.fz[s] = m * g.z + p_.ez[s];
  p_.tx[s] = 0.0; p_.ty[s] = 0.0; p_.tz[s] = 0.0;
}

void DemSystem::rebuild() {
  const std::size_t n = p_.size();
  double r_max = 0;
  for (double r : p_.radius) r_max = std::max(r_max, r);
  if (skin_ <= 0) skin_ = settings_.skin_m > 0 ? settings_.skin_m : 0.2 * r_max;
  if (skin_ <= 0) skin_ = 1e-3;  // no particles yet
  const Domain& dom = settings_.domain;
  for (int d = 0; d < 3; ++d) {
    if (!dom.periodic[static_cast<std::size_t>(d)]) continue;
    auto& c = d == 0 ? p_.x : (d == 1 ? p_.y : p_.z);
    for (double& v : c) v = dom.wrap(v, d);
  }
  // Lists reach beyond contact as far as the longest liquid bridge (cohesion) or the gas-gap
  // conduction's cut-off (gas_gap), whichever is further.
  reach_ = std::max(list_reach_m(r_max), heat_ ? heat_->pair_reach_m(r_max) : 0.0);
  const double list_skin = skin_ + reach_;
  const std::vector<std::int32_t> order = grid_.sort(p_, dom, 2.0 * r_max + list_skin);
  std::vector<std::int32_t> old_of_new(n);
  for (std::size_t k = 0; k < n; ++k) old_of_new[k] = build_slot_[static_cast<std::size_t>(order[k])];
  p_.permute(order);
  for (std::size_t s = 0; s < n; ++s) slot_of_ext_[static_cast<std::size_t>(p_.ext[s])] = static_cast<std::int32_t>(s);

  std::swap(old_pairs_, pairs_);
  grid_.build_pairs(p_, dom, list_skin, pairs_);
  carry_pair_history(old_pairs_, old_of_new, pairs_);

  std::swap(old_wall_list_, wall_list_);
  auto& wl = wall_list_;
  wl.offset.assign(n + 1, 0);
  wl.wall.clear();
  wl.element.clear();
  std::vector<std::int32_t> found;
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      found.clear();
      walls_[w]->candidates(p_.position(s), p_.radius[s] + list_skin, found);
      for (std::int32_t e : found) {
        wl.wall.push_back(static_cast<std::int16_t>(w));
        wl.element.push_back(e);
      }
    }
    wl.offset[s + 1] = static_cast<std::int32_t>(wl.wall.size());
  }
  wl.history.assign(wl.size() * static_cast<std::size_t>(wl.stride), 0.0);
  if (wl.keep_normal_force) wl.normal_force.assign(wl.size(), 0.0);
  if (wl.keep_bridges) wl.bridge.assign(wl.size(), 0.0);
  carry_wall_history(old_wall_list_, old_of_new, wl);
  wall_geometry_.assign(wl.size(), WallContactPoint{});

  x0_ = p_.x; y0_ = p_.y; z0_ = p_.z;
  build_slot_.resize(n);
  std::iota(build_slot_.begin(), build_slot_.end(), 0);
  if (buffers_.threads != threads_ || (!buffers_.extra.empty() && buffers_.extra[0].fx.size() != n))
    buffers_.resize(threads_, n);
  buffers_.balance(pairs_);
  needs_rebuild_ = false;
  ++rebuilds_;
}

void DemSystem::force_pass(bool kick_after) {
  const auto n = static_cast<std::int64_t>(p_.size());
  const double dt = settings_.time_step_s, h = 0.5 * dt;
  if (buffers_.threads != threads_ || (!buffers_.extra.empty() && buffers_.extra[0].fx.size() != p_.size()) ||
      buffers_.split.size() != static_cast<std::size_t>(threads_) + 1) {
    buffers_.resize(threads_, p_.size());
    buffers_.balance(pairs_);
  }
  PairContext pc{p_, pairs_, settings_.domain, buffers_, dt, cohesion_.get()};
  WallContext wc{p_, wall_list_, wall_geometry_, dt};
  const int ranges = threads_;
  cohesion::BridgeContext bc{p_, pairs_, settings_.domain, wall_list_, wall_geometry_};
  // Surface-water bridges are counted before the loops, from this step's wall geometry.
  const bool geometry_first = cohesion_ && cohesion_->liquid().from_surface_water && !walls_.empty();
  if (geometry_first) wall_geometry(0, n);
  if (cohesion_) cohesion_->begin_step(bc, ranges);
  // One parallel region and one barrier per force evaluation (the machine may be shared): wall
  // geometry and the pair ranges, then per slot chunk the buffers, the wall forces and the kick.
#pragma omp parallel num_threads(threads_)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const std::int64_t s0 = n * t / nt, s1 = n * (t + 1) / nt;
    if (!walls_.empty() && !geometry_first) wall_geometry(s0, s1);
    for (int q = t; q < ranges; q += nt) contact_->pair_forces(pc, q);
#pragma omp barrier
    buffers_.reduce(p_, s0, s1);
    if (!walls_.empty()) {
      contact_->wall_forces(wc, s0, s1);
      if (cohesion_) cohesion_->wall_bridges(bc, s0, s1, t);
    }
    if (kick_after) {
      for (std::int64_t s = s0; s < s1; ++s) {
        const double im = p_.inv_mass[s], ii = p_.inv_inertia[s];
        p_.vx[s] += h * p_.fx[s] * im; p_.vy[s] += h * p_.fy[s] * im; p_.vz[s] += h * p_.fz[s] * im;
        p_.wx[s] += h * p_.tx[s] * ii; p_.wy[s] += h * p_.ty[s] * ii; p_.wz[s] += h * p_.tz[s] * ii;
      }
    }
  }
  for (auto& b : buffers_.extra) { b.lo = 0; b.hi = -1; }
  if (cohesion_) bridge_stats_ = cohesion_->stats();
  if (heat_ && kick_after) heat_pass();  // heat belongs to the step; the start-up evaluation books none
}

void DemSystem::wall_geometry(std::int64_t s0, std::int64_t s1) {
  auto& wl = wall_list_;
  for (std::int64_t s = s0; s < s1; ++s) {
    std::int32_t k = wl.offset[s];
    while (k < wl.offset[s + 1]) {  // one call per wall with that wall's elements
      std::int32_t e = k;
      while (e < wl.offset[s + 1] && wl.wall[static_cast<std::size_t>(e)] == wl.wall[static_cast<std::size_t>(k)]) ++e;
      const auto len = static_cast<std::size_t>(e - k);
      walls_[static_cast<std::size_t>(wl.wall[static_cast<std::size_t>(k)])]->contacts(
          p_.position(static_cast<std::size_t>(s)), p_.radius[s],
          std::span<const std::int32_t>(&wl.element[static_cast<std::size_t>(k)], len),
          std::span<WallContactPoint>(&wall_geometry_[static_cast<std::size_t>(k)], len));
      k = e;
    }
  }
}

void DemSystem::heat_pass() {
  const double dt = settings_.time_step_s;
  heat_W_.assign(p_.size(), 0.0);
  std::fill(wall_heat_W_.begin(), wall_heat_W_.end(), 0.0);
  double gross_W = 0;
  const contact_heat::HeatContacts contacts{p_, pairs_, settings_.domain, wall_list_, wall_geometry_, wall_thermal_, dt, {}};
  contact_heat::HeatRates rates{heat_W_, wall_heat_W_, gross_W};
  heat_->pair_heat(contacts, rates);
  if (!walls_.empty()) heat_->wall_heat(contacts, rates);
  for (std::size_t s = 0; s < p_.size(); ++s) p_.heat_J[s] += heat_W_[s] * dt;
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_heat_out_J_[w] -= wall_heat_W_[w] * dt;
  contact_heat_gross_J_ += gross_W * dt;
}

double DemSystem::take_contact_heat_gross_J() { return std::exchange(contact_heat_gross_J_, 0.0); }

std::vector<double> DemSystem::take_heat_W(double window_s) {
  std::vector<double> out(size(), 0.0);
  for (std::size_t s = 0; s < p_.size(); ++s) {
    out[static_cast<std::size_t>(p_.ext[s])] = p_.heat_J[s] / window_s;
    p_.heat_J[s] = 0.0;
  }
  return out;
}

TimeStepReport DemSystem::time_step_report() const {
  double r_min = 0, m_min = 0;
  for (std::size_t s = 0; s < p_.size(); ++s)
    if (s == 0 || p_.mass[s] < m_min) { m_min = p_.mass[s]; r_min = p_.radius[s]; }
  return check_time_step(settings_, *contact_, r_min, m_min);
}

double DemSystem::kinetic_energy_J() const {
  double e = 0;
  for (std::size_t s = 0; s < p_.size(); ++s) {
    const Vec3 v = p_.velocity(s), w = p_.omega(s);
    e += 0.5 * p_.mass[s] * dot(v, v) + 0.5 * dot(w, w) / p_.inv_inertia[s];
  }
  return e;
}

Vec3 DemSystem::linear_momentum() const {
  Vec3 m{};
  for (std::size_t s = 0; s < p_.size(); ++s) m += p_.mass[s] * p_.velocity(s);
  return m;
}

Vec3 DemSystem::angular_momentum() const {
  Vec3 l{};
  for (std::size_t s = 0; s < p_.size(); ++s)
    l += p_.mass[s] * cross(p_.position(s), p_.velocity(s)) + p_.omega(s) * (1.0 / p_.inv_inertia[s]);
  return l;
}

void DemSystem::set_contact_output(bool on) {
  contact_output_ = on;
  if (!on) return;
  for (auto* l : {&pairs_, &old_pairs_}) {
    l->keep_normal_force = true;
    l->normal_force.resize(l->size(), 0.0);
  }
  for (auto* l : {&wall_list_, &old_wall_list_}) {
    l->keep_normal_force = true;
    l->normal_force.resize(l->size(), 0.0);
  }
}

std::vector<DemSystem::PairContact> DemSystem::pair_contacts() const {
  std::vector<PairContact> out;
  for_each_listed_pair(p_, pairs_, settings_.domain, [&](std::size_t i, std::size_t j, std::size_t k, double d2) {
    const double rs = p_.radius[i] + p_.radius[j];
    if (d2 >= rs * rs) return;
    const double fn = pairs_.normal_force.size() == pairs_.size() ? pairs_.normal_force[k] : 0.0;
    out.push_back({p_.id[i], p_.id[j], rs - std::sqrt(d2), fn});
  });
  return out;
}

std::vector<DemSystem::WallContact> DemSystem::wall_contacts() const {
  std::vector<WallContact> out;
  const auto& W = wall_list_;
  for (std::size_t s = 0; s + 1 < W.offset.size(); ++s)
    for (std::int32_t k = W.offset[s]; k < W.offset[s + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (kk >= wall_geometry_.size() || !wall_geometry_[kk].touching) continue;
      const double fn = W.normal_force.size() == W.size() ? W.normal_force[kk] : 0.0;
      out.push_back({p_.id[s], W.wall[kk], p_.radius[s] - wall_geometry_[kk].distance, fn});
    }
  return out;
}

std::size_t DemSystem::contacts() const {
  std::size_t c = 0;
  for_each_listed_pair(p_, pairs_, settings_.domain, [&](std::size_t i, std::size_t j, std::size_t, double d2) {
    const double rs = p_.radius[i] + p_.radius[j];
    c += d2 < rs * rs ? 1 : 0;
  });
  return c;
}

double DemSystem::bytes_per_particle() const {
  auto bytes = [](const auto& v) { return static_cast<double>(v.capacity() * sizeof(v[0])); };
  double b = 0;
  const auto& a = p_;
  for (const auto* v : {&a.x, &a.y, &a.z, &a.vx, &a.vy, &a.vz, &a.wx, &a.wy, &a.wz, &a.fx, &a.fy, &a.fz, &a.tx,
                        &a.ty, &a.tz, &a.ex, &a.ey, &a.ez, &a.radius, &a.mass, &a.inv_mass, &a.inv_inertia,
                        &a.temperature, &a.heat_J, &x0_, &y0_, &z0_})
    b += bytes(*v);
  b += bytes(a.id) + bytes(a.ext) + bytes(slot_of_ext_) + bytes(build_slot_);
  b += bytes(a.surface_water_kg) + bytes(a.bridges) + 2 * (bytes(pairs_.bridge) + bytes(wall_list_.bridge));
  // Lists count twice: a rebuild holds the old list (for the history) beside the new one.
  const auto& l = pairs_;
  b += 2 * (bytes(l.offset) + bytes(l.partner) + bytes(l.image) + bytes(l.history) + bytes(l.normal_force));
  const auto& w = wall_list_;
  b += 2 * (bytes(w.offset) + bytes(w.wall) + bytes(w.element) + bytes(w.history) + bytes(w.normal_force));
  b += bytes(wall_geometry_) + bytes(heat_W_);
  for (const auto& buf : buffers_.extra) b += 6 * bytes(buf.fx);
  return p_.size() ? b / static_cast<double>(p_.size()) : 0.0;
}

DemSystem::State DemSystem::state() const {
  State s;
  s.particles = p_;
  s.pairs = pairs_;
  s.wall_list = wall_list_;
  s.time = time_;
  s.steps = steps_;
  s.next_id = next_id_;
  s.wall_heat_out_J = wall_heat_out_J_;
  s.build_slot = build_slot_;
  s.skin_m = skin_;
  s.x0 = x0_;
  s.y0 = y0_;
  s.z0 = z0_;
  s.needs_rebuild = needs_rebuild_;
  return s;
}

void DemSystem::restore(State s, bool keep_lists) {
  p_ = std::move(s.particles);
  pairs_ = std::move(s.pairs);
  wall_list_ = std::move(s.wall_list);
  if (cohesion_) {  // a restart file holds the bridges (empty ones: none were saved)
    pairs_.keep_bridges = wall_list_.keep_bridges = true;
    pairs_.bridge.resize(pairs_.size(), 0.0);
    wall_list_.bridge.resize(wall_list_.size(), 0.0);
    p_.liquid = cohesion_->liquid().from_surface_water;
    p_.surface_water_kg.resize(p_.liquid ? p_.size() : 0, 0.0);
    p_.bridges.resize(p_.liquid ? p_.size() : 0, 0);
  }
  time_ = s.time;
  steps_ = s.steps;
  next_id_ = s.next_id;
  wall_heat_out_J_ = std::move(s.wall_heat_out_J);
  build_slot_ = std::move(s.build_slot);
  skin_ = s.skin_m;
  slot_of_ext_.assign(p_.size(), 0);
  for (std::size_t k = 0; k < p_.size(); ++k) slot_of_ext_[static_cast<std::size_t>(p_.ext[k])] = static_cast<std::int32_t>(k);
  x0_ = p_.x; y0_ = p_.y; z0_ = p_.z;
  for (auto& w : walls_) w->move_to(time_);
  buffers_.resize(threads_, p_.size());
  needs_rebuild_ = true;  // the continuing run rebuilds at the same step (restart points force one)
  forces_ready_ = true;   // the forces of the last step came with the state
  if (contact_output_) set_contact_output(true);  // the file's lists may not have kept the forces
  if (keep_lists && s.x0.size() == p_.size() && s.y0.size() == p_.size() && s.z0.size() == p_.size()) {
    x0_ = std::move(s.x0);
    y0_ = std::move(s.y0);
    z0_ = std::move(s.z0);
    needs_rebuild_ = s.needs_rebuild;
    wall_geometry_.assign(wall_list_.size(), WallContactPoint{});
    buffers_.balance(pairs_);  // as the last rebuild left it: the list is the same
  }
}

}  // namespace kiln::particles::dem
