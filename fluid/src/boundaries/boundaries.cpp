#include "boundaries/boundaries.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "grid/grid.hpp"
#include "grid/shapes.hpp"
#include "kiln/scene/humidity.hpp"
#include "kiln/scene/quantities.hpp"
#include "kiln/scene/vectors.hpp"

namespace kiln::fluid {

Boundaries::Boundaries(const Layout& layout, std::vector<BoundaryPatch> side_patches)
    : patches_(std::move(side_patches)) {
  for (int s = 0; s < 6; ++s) {
    const int d = s / 2;
    extent_[s] = {layout.n[(d + 1) % 3], layout.n[(d + 2) % 3]};
    face_patch_[s].assign(static_cast<std::size_t>(extent_[s][0] * extent_[s][1]), s);
  }
  update_uniform();
}

void Boundaries::update_uniform() {
  for (int s = 0; s < 6; ++s) {
    const auto& f = face_patch_[s];
    const bool same = std::all_of(f.begin(), f.end(), [&](int id) { return id == f.front(); });
    uniform_[s] = same && !f.empty() ? &patches_[static_cast<std::size_t>(f.front())] : nullptr;
  }
}

double BoundaryPatch::scheduled_normal_velocity(double t) const {
  const auto& ts = schedule_time_s;
  const auto& us = schedule_normal_velocity_m_s;
  if (t <= ts.front()) return us.front();
  if (t >= ts.back()) return us.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());  // ts[k-1] <= t < ts[k]
  const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
  return (1.0 - w) * us[k - 1] + w * us[k];
}

bool Boundaries::has_schedules() const {
  return std::any_of(patches_.begin(), patches_.end(), [](const BoundaryPatch& p) { return p.scheduled(); });
}

bool Boundaries::apply_schedules(double t) {
  bool any = false;
  for (auto& p : patches_)
    if (p.scheduled()) {
      p.velocity_m_s[static_cast<std::size_t>(p.normal_axis)] = p.inward_sign * p.scheduled_normal_velocity(t);
      any = true;
    }
  return any;
}

bool Boundaries::has(BoundaryType t) const {
  for (int s = 0; s < 6; ++s)
    for (const int id : face_patch_[s])
      if (patches_[static_cast<std::size_t>(id)].type == t) return true;
  return false;
}

template <class Inside>
std::size_t Boundaries::add_patch(const Grid& grid, int side, BoundaryPatch patch, Inside&& inside) {
  const int d = side / 2;
  const int e1 = (d + 1) % 3;
  const int e2 = (d + 2) % 3;
  const int id = static_cast<int>(patches_.size());
  patches_.push_back(std::move(patch));
  std::size_t faces = 0;
  for (int b = 0; b < extent_[side][1]; ++b)
    for (int a = 0; a < extent_[side][0]; ++a) {
      std::array<int, 3> c{};
      c[d] = (side % 2 == 0) ? 0 : grid.n()[d] - 1;
      c[e1] = a;
      c[e2] = b;
      auto x = grid.centre(c[0], c[1], c[2]);
      x[d] = grid.origin()[d] + (side % 2 == 0 ? 0.0 : grid.n()[d] * grid.h()[d]);
      if (!inside(x)) continue;
      face_patch_[side][static_cast<std::size_t>(a + extent_[side][0] * b)] = id;
      ++faces;
    }
  update_uniform();
  return faces;
}

namespace {

// "the grid spans x 0..0.15, y 0..0.09, z 0..0.09 m and x_min lies at x = 0 m"
std::string describe_side(const Grid& grid, int side) {
  const int d = side / 2;
  const double at = grid.origin()[d] + (side % 2 == 0 ? 0.0 : grid.n()[d] * grid.h()[d]);
  return fmt::format("the grid spans {} and {} lies at {} = {:g} m", grid.extent(), side_names[side], "xyz"[d], at);
}

// An incompressible gas that flows in must leave somewhere: inlets need a pressure outlet.
void require_outlet(const Params& b, const Boundaries& boundaries) {
  if (!boundaries.has(BoundaryType::inlet) || boundaries.has(BoundaryType::outlet)) return;
  std::string inlets;
  for (const auto& p : boundaries.patches())
    if (p.type == BoundaryType::inlet) inlets += (inlets.empty() ? "" : ", ") + p.name;
  b.fail(fmt::format("the gas flows in through the inlet {} but no side or patch is an outlet: an incompressible gas "
                     "that flows in must leave; make a side (or a [[fluid.boundaries.patch]]) type = \"outlet\"",
                     inlets));
}

void read_wall(const Params& t, int side, const BoundaryDefaults&, BoundaryPatch& p) {
  const int d = side / 2;
  p.velocity_m_s = read_velocity_or(t, "velocity_m_s", {0, 0, 0});
  if (p.velocity_m_s[d] != 0.0)
    t.fail("velocity_m_s", fmt::format("a wall moves only along itself: the component normal to {} must be 0",
                                       side_names[side]));
  if (t.has("temperature_K")) p.temperature_K = t.number("temperature_K", quantity::temperature_K);
}

void read_inlet(const Params& t, int side, const BoundaryDefaults& def, BoundaryPatch& p) {
  const int d = side / 2;
  if (t.has("schedule_time_s")) {
    if (t.has("normal_velocity_m_s") || t.has("velocity_m_s"))
      t.fail("schedule_time_s", "a scheduled inlet takes its velocity from schedule_normal_velocity_m_s: "
                                "remove normal_velocity_m_s / velocity_m_s");
    p.schedule_time_s = t.numbers("schedule_time_s", quantity::time_s);
    p.schedule_normal_velocity_m_s =
        t.numbers("schedule_normal_velocity_m_s", quantity::speed_m_per_s, p.schedule_time_s.size());
    if (p.schedule_time_s.empty()) t.fail("schedule_time_s", "give at least one time");
    for (std::size_t k = 1; k < p.schedule_time_s.size(); ++k)
      if (!(p.schedule_time_s[k] > p.schedule_time_s[k - 1]))
        t.fail("schedule_time_s", "the times must increase strictly");
    p.normal_axis = d;
    p.inward_sign = side % 2 == 0 ? 1.0 : -1.0;
    p.velocity_m_s[d] = p.inward_sign * p.scheduled_normal_velocity(0.0);
  } else if (t.has("normal_velocity_m_s")) {
    const double un = t.number("normal_velocity_m_s", quantity::speed_m_per_s);
    p.velocity_m_s[d] = side % 2 == 0 ? un : -un;
  } else {
    p.velocity_m_s = read_velocity(t, "velocity_m_s");
    const double inward = side % 2 == 0 ? p.velocity_m_s[d] : -p.velocity_m_s[d];
    if (inward < 0.0)
      t.fail("velocity_m_s", fmt::format("an inlet on {} needs a velocity pointing into the domain", side_names[side]));
  }
  p.temperature_K = t.number_or("temperature_K", def.temperature_K, quantity::temperature_K);
  p.vapour_mass_fraction = read_vapour_mass_fraction(t, *p.temperature_K, def.pressure_Pa, def.vapour_mass_fraction);
}

void read_outlet(const Params& t, int, const BoundaryDefaults& def, BoundaryPatch& p) {
  p.pressure_Pa = t.number_or("pressure_Pa", def.pressure_Pa, quantity::pressure_Pa);
  p.temperature_K = t.number_or("backflow_temperature_K", def.temperature_K, quantity::temperature_K);
  p.vapour_mass_fraction = t.number_or("backflow_vapour_mass_fraction", def.vapour_mass_fraction, quantity::mass_fraction);
}

void read_nothing(const Params&, int, const BoundaryDefaults&, BoundaryPatch&) {}

// The order is that of the valid names in the error for an unknown type.
constexpr BoundaryTypeEntry types[] = {
    {"wall", "no-slip wall, adiabatic or at a fixed temperature", BoundaryType::wall,
     "velocity_m_s [m/s] ([0, 0, 0]): tangential only, a moving lid; temperature_K [K] (absent: adiabatic)",
     "x_min = { type = \"wall\", temperature_K = 350.0 }", read_wall},
    {"inlet", "gas in at a given (interstitial) velocity, temperature and humidity", BoundaryType::inlet,
     "velocity_m_s [m/s] (pointing in) or normal_velocity_m_s [m/s] (>= 0) or schedule_time_s [s] with "
     "schedule_normal_velocity_m_s [m/s]; temperature_K [K] (initial); vapour_mass_fraction [-] (initial) or "
     "relative_humidity [-]",
     "x_min = { type = \"inlet\", normal_velocity_m_s = 1.0, temperature_K = 413.0 }", read_inlet},
    {"outlet", "fixed static pressure (hydrostatic along the outlet); backflow enters at the given state",
     BoundaryType::outlet,
     "pressure_Pa [Pa] (initial): at the height of origin_m; backflow_temperature_K [K] (initial); "
     "backflow_vapour_mass_fraction [-] (initial)",
     "x_max = { type = \"outlet\", pressure_Pa = 101325.0 }", read_outlet},
    {"symmetry", "mirror plane: no normal flow, no normal gradient", BoundaryType::symmetry, "",
     "y_min = { type = \"symmetry\" }", read_nothing},
    {"periodic", "the gas leaving one side enters the opposite one; both sides of the direction", BoundaryType::periodic,
     "", "z_min = { type = \"periodic\" }", read_nothing},
};

BoundaryPatch read_patch(const Params& t, std::string name, int side, const BoundaryDefaults& def) {
  const auto& row = entry_named(boundary_types(), "boundary", t, "type");
  BoundaryPatch p;
  p.name = std::move(name);
  p.type = row.type;
  row.read(t, side, def, p);
  return p;
}

}  // namespace

std::span<const BoundaryTypeEntry> boundary_types() { return types; }

Boundaries read_boundaries(const Params& fluid, const Layout& layout, const BoundaryDefaults& defaults) {
  const auto b = fluid.table("boundaries");
  std::vector<BoundaryPatch> sides;
  for (int s = 0; s < 6; ++s) {
    if (!b.has(side_names[s]))
      b.fail(fmt::format("missing side {}: give each of x_min, x_max, y_min, y_max, z_min, z_max a type "
                         "(wall, inlet, outlet, symmetry or periodic)", side_names[s]));
    sides.push_back(read_patch(b.table(side_names[s]), side_names[s], s, defaults));
  }
  for (int d = 0; d < 3; ++d) {
    const bool lo = sides[static_cast<std::size_t>(2 * d)].type == BoundaryType::periodic;
    const bool hi = sides[static_cast<std::size_t>(2 * d + 1)].type == BoundaryType::periodic;
    if (lo != hi)
      b.fail(side_names[2 * d + (lo ? 1 : 0)],
             fmt::format("{} is periodic, so {} must be periodic too", side_names[2 * d + (lo ? 0 : 1)],
                         side_names[2 * d + (lo ? 1 : 0)]));
  }
  return Boundaries(layout, std::move(sides));
}

void read_boundary_patches(const Params& fluid, const Grid& grid, const BoundaryDefaults& defaults,
                           Boundaries& boundaries) {
  const auto b = fluid.table("boundaries");
  for (const auto& t : b.tables("patch")) {
    const std::string side_name = t.choice("side", {side_names.begin(), side_names.end()});
    int side = 0;
    while (side_names[side] != side_name) ++side;
    if (boundaries.periodic(side / 2)) t.fail("side", fmt::format("{} is periodic; a patch cannot replace it", side_name));
    const std::string name = t.string_or("name", fmt::format("patch on {}", side_name));
    BoundaryPatch patch = read_patch(t, name, side, defaults);
    if (patch.type == BoundaryType::periodic) t.fail("type", "a patch cannot be periodic: make the whole side periodic");
    Shape region;
    region.kind = Shape::Kind::box;
    region.min_m = read_point(t, "min_m");
    region.max_m = read_point(t, "max_m");
    const std::size_t faces = boundaries.add_patch(grid, side, std::move(patch), [&](const std::array<double, 3>& x) {
      // the face centre lies on the side plane; accept it within a rounding margin along the normal
      auto y = x;
      const int d = side / 2;
      y[d] = std::clamp(y[d], region.min_m[d], region.max_m[d]);
      return std::abs(y[d] - x[d]) <= 1e-9 * (1.0 + std::abs(x[d])) && region.contains(y);
    });
    if (faces == 0)
      t.fail("min_m", fmt::format("the patch's box x {:g}..{:g}, y {:g}..{:g}, z {:g}..{:g} m covers the centre of no "
                                  "face of {}: {}",
                                  region.min_m[0], region.max_m[0], region.min_m[1], region.max_m[1], region.min_m[2],
                                  region.max_m[2], side_name, describe_side(grid, side)));
  }
  require_outlet(b, boundaries);
}

}  // namespace kiln::fluid
