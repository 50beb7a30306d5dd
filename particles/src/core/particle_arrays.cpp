#include "core/particle_arrays.hpp"

#include <utility>

namespace kiln::particles::dem {

namespace {

// Applies `f` to every per-slot array, so that append/remove/permute never forget one.
template <class A, class F>
void for_each_array(A& a, F&& f) {
  f(a.x); f(a.y); f(a.z); f(a.vx); f(a.vy); f(a.vz); f(a.wx); f(a.wy); f(a.wz);
  f(a.fx); f(a.fy); f(a.fz); f(a.tx); f(a.ty); f(a.tz); f(a.ex); f(a.ey); f(a.ez);
  f(a.radius); f(a.mass); f(a.inv_mass); f(a.inv_inertia); f(a.temperature); f(a.heat_J);
  f(a.id); f(a.ext);
  if (a.liquid) { f(a.surface_water_kg); f(a.bridges); }
}

}  // namespace

void ParticleArrays::append(const Vec3& p, const Vec3& v, const Vec3& w, double radius_m, double mass_kg,
                            double temperature_K, std::int64_t particle_id, std::int32_t external_index) {
  for_each_array(*this, [](auto& a) { a.emplace_back(); });
  const std::size_t s = size() - 1;
  x[s] = p.x; y[s] = p.y; z[s] = p.z;
  vx[s] = v.x; vy[s] = v.y; vz[s] = v.z;
  wx[s] = w.x; wy[s] = w.y; wz[s] = w.z;
  temperature[s] = temperature_K;
  id[s] = particle_id;
  ext[s] = external_index;
  set_mass_radius(s, mass_kg, radius_m);
}

void ParticleArrays::set_mass_radius(std::size_t s, double mass_kg, double radius_m) {
  radius[s] = radius_m;
  mass[s] = mass_kg;
  inv_mass[s] = 1.0 / mass_kg;
  inv_inertia[s] = 1.0 / (0.4 * mass_kg * radius_m * radius_m);
}

void ParticleArrays::swap_remove(std::size_t s) {
  const std::size_t last = size() - 1;
  for_each_array(*this, [&](auto& a) {
    if (s != last) a[s] = a[last];
    a.pop_back();
  });
}

void ParticleArrays::permute(const std::vector<std::int32_t>& new_to_old) {
  for_each_array(*this, [&](auto& a) {
    auto copy = a;
    for (std::size_t k = 0; k < new_to_old.size(); ++k) a[k] = copy[static_cast<std::size_t>(new_to_old[k])];
  });
}

}  // namespace kiln::particles::dem
