#include "sources/prescribed.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "grid/shapes.hpp"
#include "kiln/io/hdf5.hpp"

namespace kiln::fluid {

namespace {

using enum bridge::FieldId;

// Applies the value keys present in `t` to the cells selected by `inside`.
template <class Inside>
void apply_values(const Params& t, const Grid& grid, PrescribedSources& s, Inside&& inside) {
  struct Key {
    const char* key;
    bridge::FieldId field;
    Range range;
  };
  const Key keys[] = {
      {"heat_source_W_m3", heat_source, Range::any()},
      {"vapour_source_kg_m3_s", vapour_source, Range::any()},
      {"vapour_enthalpy_source_W_m3", vapour_enthalpy_source, Range::any()},
      {"drag_coefficient_kg_m3_s", drag_coefficient, Range::non_negative()},
  };
  const auto& l = grid.layout();
  std::optional<double> porosity;
  if (t.has("porosity")) porosity = t.number("porosity", Range::left_open(0, 1));
  std::vector<double> momentum;
  if (t.has("drag_momentum_N_m3")) momentum = t.numbers("drag_momentum_N_m3", Range::any(), 3);
  std::vector<std::pair<std::vector<double>*, double>> values;
  for (const auto& k : keys)
    if (t.has(k.key)) values.emplace_back(&s.fields[k.field], t.number(k.key, k.range));
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t) {
    if (!inside(grid.centre(i, j, k))) return;
    const auto c = l.compact(i, j, k);
    if (porosity) s.fields[solid_volume_fraction][c] = 1.0 - *porosity;
    for (auto& [field, v] : values) (*field)[c] = v;
    if (!momentum.empty())
      for (int d = 0; d < 3; ++d)
        s.fields[drag_momentum_explicit][3 * c + static_cast<std::size_t>(d)] = momentum[static_cast<std::size_t>(d)];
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
  int found = 0;
  std::vector<std::string_view> names;
  for (const auto& info : bridge::catalogue(ParticleSources::direction)) {
    const std::string name{info.name};
    names.push_back(info.name);
    if (!file.root().has(name)) continue;
    auto data = file.root().read_doubles(name);
    const std::size_t expect = cells * static_cast<std::size_t>(info.components);
    if (data.size() != expect)
      t.fail("file", fmt::format("{}: dataset '{}' has {} values, the grid needs {} ({} per cell, x fastest)",
                                 path.string(), name, data.size(), expect, info.components));
    s.fields[info.id] = std::move(data);
    ++found;
  }
  if (found == 0)
    t.fail("file", fmt::format("{} holds none of the datasets {}", path.string(), fmt::join(names, ", ")));
  spdlog::info("prescribed sources: {} fields from {}", found, path.string());
}

}  // namespace

PrescribedSources read_prescribed(const Params& fluid, const Grid& grid, const std::filesystem::path& scene_dir) {
  const std::size_t n = grid.layout().cells();
  PrescribedSources s;
  for (const auto& info : bridge::catalogue(ParticleSources::direction)) s.fields[info.id].assign(info.components * n, 0.0);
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
