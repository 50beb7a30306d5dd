#include "sources/prescribed.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "grid/shapes.hpp"
#include "kiln/io/hdf5.hpp"

namespace kiln::fluid {

namespace {

// Applies the value keys present in `t` to the cells selected by `inside`.
template <class Inside>
void apply_values(const Params& t, const Grid& grid, PrescribedSources& s, Inside&& inside) {
  struct Key {
    const char* key;
    std::vector<double>* field;
    Range range;
  };
  const Key keys[] = {
      {"heat_source_W_m3", &s.heat_source, Range::any()},
      {"vapour_source_kg_m3_s", &s.vapour_source, Range::any()},
      {"vapour_enthalpy_source_W_m3", &s.vapour_enthalpy_source, Range::any()},
      {"drag_coefficient_kg_m3_s", &s.drag_coefficient, Range::non_negative()},
  };
  const auto& l = grid.layout();
  std::optional<double> porosity;
  if (t.has("porosity")) porosity = t.number("porosity", Range::left_open(0, 1));
  std::vector<double> momentum;
  if (t.has("drag_momentum_N_m3")) momentum = t.numbers("drag_momentum_N_m3", Range::any(), 3);
  std::vector<std::pair<std::vector<double>*, double>> values;
  for (const auto& k : keys)
    if (t.has(k.key)) values.emplace_back(k.field, t.number(k.key, k.range));
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t) {
    if (!inside(grid.centre(i, j, k))) return;
    const auto c = l.compact(i, j, k);
    if (porosity) s.solid_volume_fraction[c] = 1.0 - *porosity;
    for (auto& [field, v] : values) (*field)[c] = v;
    if (!momentum.empty())
      for (int d = 0; d < 3; ++d) s.drag_momentum_explicit[3 * c + static_cast<std::size_t>(d)] = momentum[static_cast<std::size_t>(d)];
  });
}

void read_file(const Params& t, const std::filesystem::path& path, std::size_t cells, PrescribedSources& s) {
  h5::File file = [&] {
    try {
      return h5::File::open_read(path);
    } catch (const std::exception& e) {
      t.fail("file", fmt::format("cannot read {}: {}", path.string(), e.what()));
    }
  }();
  std::vector<std::vector<double>*> fields{&s.solid_volume_fraction, &s.drag_coefficient, &s.drag_momentum_explicit,
                                           &s.heat_source, &s.vapour_source, &s.vapour_enthalpy_source};
  int found = 0;
  for (std::size_t f = 0; f < particle_source_fields.size(); ++f) {
    const auto& info = particle_source_fields[f];
    const std::string name{info.name};
    if (!file.root().has(name)) continue;
    auto data = file.root().read_doubles(name);
    const std::size_t expect = cells * static_cast<std::size_t>(info.components);
    if (data.size() != expect)
      t.fail("file", fmt::format("{}: dataset '{}' has {} values, the grid needs {} ({} per cell, x fastest)",
                                 path.string(), name, data.size(), expect, info.components));
    *fields[f] = std::move(data);
    ++found;
  }
  if (found == 0)
    t.fail("file", fmt::format("{} holds none of the datasets solid_volume_fraction, drag_coefficient, "
                               "drag_momentum_explicit, heat_source, vapour_source, vapour_enthalpy_source",
                               path.string()));
  spdlog::info("prescribed sources: {} fields from {}", found, path.string());
}

}  // namespace

PrescribedSources read_prescribed(const Params& fluid, const Grid& grid, const std::filesystem::path& scene_dir) {
  const std::size_t n = grid.layout().cells();
  PrescribedSources s;
  s.solid_volume_fraction.assign(n, 0.0);
  s.drag_coefficient.assign(n, 0.0);
  s.drag_momentum_explicit.assign(3 * n, 0.0);
  s.heat_source.assign(n, 0.0);
  s.vapour_source.assign(n, 0.0);
  s.vapour_enthalpy_source.assign(n, 0.0);
  const auto t = fluid.optional_table("prescribed");
  if (!t) return s;
  apply_values(*t, grid, s, [](const std::array<double, 3>&) { return true; });
  for (const auto& r : t->tables("region")) {
    const Shape shape = read_shape(r);
    apply_values(r, grid, s, [&](const std::array<double, 3>& x) { return shape.contains(x); });
  }
  if (t->has("file")) {
    std::filesystem::path path = t->string("file");
    if (path.is_relative()) path = scene_dir / path;
    read_file(*t, path, n, s);
  }
  if (const auto drag = t->optional_table("drag")) s.bed_drag = select<BedDrag>(bed_drag_models(), "bed drag", *drag);
  return s;
}

}  // namespace kiln::fluid
