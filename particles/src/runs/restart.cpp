#include "runs/restart.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "runs/dem_scene.hpp"
#include "kiln/io/restart_io.hpp"

namespace kiln::particles::dem {

namespace {

// Every double array of ParticleArrays with its dataset name (one list for writing and reading).
template <class A>
auto double_arrays(A& a) {
  return std::vector<std::pair<const char*, decltype(&a.x)>>{
      {"x", &a.x}, {"y", &a.y}, {"z", &a.z}, {"vx", &a.vx}, {"vy", &a.vy}, {"vz", &a.vz},
      {"wx", &a.wx}, {"wy", &a.wy}, {"wz", &a.wz}, {"fx", &a.fx}, {"fy", &a.fy}, {"fz", &a.fz},
      {"tx", &a.tx}, {"ty", &a.ty}, {"tz", &a.tz}, {"ex", &a.ex}, {"ey", &a.ey}, {"ez", &a.ez},
      {"radius", &a.radius}, {"mass", &a.mass}, {"inv_mass", &a.inv_mass}, {"inv_inertia", &a.inv_inertia},
      {"temperature", &a.temperature}, {"heat_J", &a.heat_J}};
}

template <class V>
std::vector<std::int64_t> widen(const V& v) {
  return {v.begin(), v.end()};
}
// `V` is the DEM's Array<T> or a std::vector<T>.
template <class V>
V narrow(const std::vector<std::int64_t>& v) {
  V out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = static_cast<typename V::value_type>(v[k]);
  return out;
}

// Empty arrays are left out (and read back as empty). HDF5 takes std::vector, the DEM holds Array.
void put(const h5::Group& g, const std::string& name, const std::vector<double>& v) {
  if (!v.empty()) g.write(name, v, {v.size()});
}
void put(const h5::Group& g, const std::string& name, const std::vector<std::int64_t>& v) {
  if (!v.empty()) g.write(name, v, {v.size()});
}
template <class T>
void put(const h5::Group& g, const std::string& name, const Array<T>& v) {
  put(g, name, std::vector<T>(v.begin(), v.end()));
}
std::vector<double> get_doubles(const h5::Group& g, const std::string& name) {
  return g.has(name) ? g.read_doubles(name) : std::vector<double>{};
}
Array<double> get_array(const h5::Group& g, const std::string& name) {
  const auto v = get_doubles(g, name);
  return {v.begin(), v.end()};
}
std::vector<std::int64_t> get_ints(const h5::Group& g, const std::string& name) {
  return g.has(name) ? g.read_ints(name) : std::vector<std::int64_t>{};
}

}  // namespace

void write_restart(const std::filesystem::path& file, const DemSystem::State& s, const RestartExtras& extras) {
  h5::write_file_whole(file, [&](const h5::Group& root) {
    root.set_attribute("format", std::string_view{"kiln dem restart 1"});
    write_state(root, s, extras);
  });
}

DemSystem::State read_restart(const std::filesystem::path& file, RestartExtras& extras) {
  auto f = h5::File::open_read(file);
  return read_state(f.root(), extras);
}

void write_state(const h5::Group& root, const DemSystem::State& s, const RestartExtras& extras) {
  {
    root.set_attribute("time_s", s.time);
    root.set_attribute("steps", s.steps);
    root.set_attribute("next_id", s.next_id);
    root.set_attribute("skin_m", s.skin_m);
    const auto p = root.create_group("particles");
    for (const auto& [name, v] : double_arrays(s.particles)) put(p, name, *v);
    put(p, "id", s.particles.id);
    put(p, "ext", widen(s.particles.ext));
    put(p, "surface_water_kg", s.particles.surface_water_kg);  // surface-water cohesion only
    put(p, "bridges", widen(s.particles.bridges));
    put(p, "build_slot", widen(s.build_slot));
    put(p, "x0", s.x0);
    put(p, "y0", s.y0);
    put(p, "z0", s.z0);
    p.set_attribute("needs_rebuild", static_cast<std::int64_t>(s.needs_rebuild));
    const auto pl = root.create_group("pairs");
    pl.set_attribute("stride", static_cast<std::int64_t>(s.pairs.stride));
    pl.set_attribute("keep_normal_force", static_cast<std::int64_t>(s.pairs.keep_normal_force));
    put(pl, "offset", widen(s.pairs.offset));
    put(pl, "partner", widen(s.pairs.partner));
    put(pl, "image", widen(s.pairs.image));
    put(pl, "history", s.pairs.history);
    put(pl, "normal_force", s.pairs.normal_force);
    put(pl, "bridge", s.pairs.bridge);  // liquid bridges (cohesion only)
    const auto wl = root.create_group("walls");
    wl.set_attribute("stride", static_cast<std::int64_t>(s.wall_list.stride));
    wl.set_attribute("keep_normal_force", static_cast<std::int64_t>(s.wall_list.keep_normal_force));
    put(wl, "offset", widen(s.wall_list.offset));
    put(wl, "wall", widen(s.wall_list.wall));
    put(wl, "element", widen(s.wall_list.element));
    put(wl, "history", s.wall_list.history);
    put(wl, "normal_force", s.wall_list.normal_force);
    put(wl, "bridge", s.wall_list.bridge);
    put(wl, "heat_out_J", s.wall_heat_out_J);
    const auto t = root.create_group("text");
    std::string keys;
    for (const auto& [k, v] : extras.text) {
      keys += (keys.empty() ? "" : "\n") + k;
      t.set_attribute(k, std::string_view{v});
    }
    t.set_attribute("keys", std::string_view{keys});
    restart::write_arrays(root.create_group("numbers"), extras.numbers);
  }
}

DemSystem::State read_state(const h5::Group& root, RestartExtras& extras) {
  DemSystem::State s;
  s.time = root.double_attribute("time_s");
  s.steps = root.int_attribute("steps");
  s.next_id = root.int_attribute("next_id");
  s.skin_m = root.double_attribute("skin_m");
  const auto p = root.open_group("particles");
  for (const auto& [name, v] : double_arrays(s.particles)) *v = get_array(p, name);
  s.particles.id = narrow<Array<std::int64_t>>(get_ints(p, "id"));
  s.particles.ext = narrow<Array<std::int32_t>>(get_ints(p, "ext"));
  s.particles.surface_water_kg = get_array(p, "surface_water_kg");
  s.particles.bridges = narrow<Array<std::int32_t>>(get_ints(p, "bridges"));
  s.build_slot = narrow<std::vector<std::int32_t>>(get_ints(p, "build_slot"));
  s.x0 = get_array(p, "x0");
  s.y0 = get_array(p, "y0");
  s.z0 = get_array(p, "z0");
  s.needs_rebuild = !p.has_attribute("needs_rebuild") || p.int_attribute("needs_rebuild") != 0;
  const auto pl = root.open_group("pairs");
  s.pairs.stride = static_cast<int>(pl.int_attribute("stride"));
  s.pairs.keep_normal_force = pl.int_attribute("keep_normal_force") != 0;
  s.pairs.offset = narrow<Array<std::int32_t>>(get_ints(pl, "offset"));
  s.pairs.partner = narrow<Array<std::int32_t>>(get_ints(pl, "partner"));
  s.pairs.image = narrow<Array<std::uint8_t>>(get_ints(pl, "image"));
  s.pairs.history = get_array(pl, "history");
  s.pairs.normal_force = get_array(pl, "normal_force");
  s.pairs.bridge = get_array(pl, "bridge");
  const auto wl = root.open_group("walls");
  s.wall_list.stride = static_cast<int>(wl.int_attribute("stride"));
  s.wall_list.keep_normal_force = wl.int_attribute("keep_normal_force") != 0;
  s.wall_list.offset = narrow<Array<std::int32_t>>(get_ints(wl, "offset"));
  s.wall_list.wall = narrow<Array<std::int16_t>>(get_ints(wl, "wall"));
  s.wall_list.element = narrow<Array<std::int32_t>>(get_ints(wl, "element"));
  s.wall_list.history = get_array(wl, "history");
  s.wall_list.normal_force = get_array(wl, "normal_force");
  s.wall_list.bridge = get_array(wl, "bridge");
  s.wall_heat_out_J = get_doubles(wl, "heat_out_J");
  extras = {};
  const auto t = root.open_group("text");
  const auto text_keys = restart::read_arrays(t);  // the same "keys" attribute, no datasets: empty arrays
  for (const auto& [k, unused] : text_keys) extras.text[k] = t.string_attribute(k);
  extras.numbers = restart::read_arrays(root.open_group("numbers"));
  return s;
}

RestartExtras scene_extras(const DemScene& d) {
  RestartExtras x;
  for (std::size_t k = 0; k < d.inserters.size(); ++k)
    x.text[fmt::format("insertion_{}", k + 1)] = d.inserters[k]->random_state();
  for (std::size_t k = 0; k < d.outlets.size(); ++k) {
    const auto& o = d.outlets[k];
    x.numbers[fmt::format("outlet_{}", k + 1)] = {static_cast<double>(o.count), o.mass_kg, o.water_kg, o.enthalpy_J,
                                                  o.temperature_mass_sum};
  }
  return x;
}

void apply_scene_extras(DemScene& d, const RestartExtras& x) {
  for (std::size_t k = 0; k < d.inserters.size(); ++k) {
    const auto it = x.text.find(fmt::format("insertion_{}", k + 1));
    if (it != x.text.end()) d.inserters[k]->set_random_state(it->second);
  }
  for (std::size_t k = 0; k < d.outlets.size(); ++k) {
    const auto it = x.numbers.find(fmt::format("outlet_{}", k + 1));
    if (it == x.numbers.end() || it->second.size() != 5) continue;
    auto& o = d.outlets[k];
    o.count = static_cast<std::int64_t>(it->second[0]);
    o.mass_kg = it->second[1];
    o.water_kg = it->second[2];
    o.enthalpy_J = it->second[3];
    o.temperature_mass_sum = it->second[4];
  }
}

}  // namespace kiln::particles::dem
