#include "output/field_writer.hpp"

#include <fmt/format.h>

#include "kiln/io/text_file.hpp"

#include "kiln/scene/quantities.hpp"
#include "kiln/scene/vectors.hpp"

namespace kiln::fluid {

FieldWriter::FieldWriter(const std::filesystem::path& dir, const CartesianBlock& block, bool append)
    : dir_(dir), block_(block),
      file_(append ? h5::File::open_write(dir / "fields.h5") : h5::File::create(dir / "fields.h5")) {
  if (append) {
    for (const auto& name : file_.root().children())
      if (name.starts_with("step_")) {
        groups_.push_back(name);
        times_.push_back(file_.root().open_group(name).double_attribute("time_s"));
      }
    return;
  }
  const auto g = file_.root().create_group("grid");
  g.write("origin_m", block.origin_m, {3}, "m");
  g.write("spacing_m", block.spacing_m, {3}, "m");
  const std::vector<std::int64_t> counts{block.counts[0], block.counts[1], block.counts[2]};
  g.write("counts", counts, {3});
  std::vector<double> solid(block.solid.begin(), block.solid.end());
  g.write("solid", solid, {static_cast<std::size_t>(block.counts[2]), static_cast<std::size_t>(block.counts[1]),
                           static_cast<std::size_t>(block.counts[0])});
}

void FieldWriter::write(const FluidSolver& solver) {
  // Readers can tell a transported vapour field from one held at its initial value.
  if (times_.empty() && !file_.root().has_attribute("vapour_solved"))
    file_.root().set_attribute("vapour_solved", std::int64_t{solver.solves_vapour() ? 1 : 0});
  const auto name = fmt::format("step_{:06d}", groups_.empty() ? 0 : std::stoul(groups_.back().substr(5)) + 1);
  std::size_t values = 1;  // the gas volume fraction
  for (const auto& info : bridge::catalogue(GasFields::direction)) values += info.components;
  file_.reserve(values * block_.cell_count() * sizeof(double));
  const auto g = file_.root().create_group(name);
  g.set_attribute("time_s", solver.time());
  const auto& n = block_.counts;
  const std::vector<std::size_t> shape{static_cast<std::size_t>(n[2]), static_cast<std::size_t>(n[1]),
                                       static_cast<std::size_t>(n[0])};
  const GasFields f = solver.gas_fields();
  for (const auto& info : bridge::catalogue(GasFields::direction)) {
    auto s = shape;
    if (info.components == 3) s.push_back(3);
    g.write(std::string(info.name), f[info.id], s, info.unit);
  }
  const auto& st = solver.state();
  const auto& l = solver.grid().layout();
  std::vector<double> eps(l.cells());
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) { eps[l.compact(i, j, k)] = st.eps[static_cast<std::size_t>(p)]; });
  g.write("gas_volume_fraction", eps, shape, "1");
  file_.flush();
  times_.push_back(solver.time());
  groups_.push_back(name);
  write_xdmf();
}

// The snapshots of every time are one grid named "gas" (a block name must not change with the time),
// and fields.h5 is named by its absolute path: ParaView's Xdmf3 readers append a relative name to the
// .xmf path up to its last '/', which for "fields.xmf" opened by a bare relative name reads
// "fields.xmffields.h5" (cases/runner/run_xdmf.py says more).
void FieldWriter::write_xdmf() const {
  const auto& n = block_.counts;
  const std::string h5 = std::filesystem::absolute(dir_ / "fields.h5").lexically_normal().string();
  std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
                  "  <Grid Name=\"gas\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t s = 0; s < times_.size(); ++s) {
    const auto& group = groups_[s];
    x += fmt::format("   <Grid Name=\"gas\" GridType=\"Uniform\">\n    <Time Value=\"{:.9g}\"/>\n", times_[s]);
    x += fmt::format("    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"{} {} {}\"/>\n", n[2] + 1, n[1] + 1, n[0] + 1);
    x += "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n";
    x += fmt::format("     <DataItem Dimensions=\"3\" Format=\"XML\">{:.9g} {:.9g} {:.9g}</DataItem>\n", block_.origin_m[2],
                     block_.origin_m[1], block_.origin_m[0]);
    x += fmt::format("     <DataItem Dimensions=\"3\" Format=\"XML\">{:.9g} {:.9g} {:.9g}</DataItem>\n", block_.spacing_m[2],
                     block_.spacing_m[1], block_.spacing_m[0]);
    x += "    </Geometry>\n";
    auto attr = [&](std::string_view field, int comps, const std::string& path) {
      x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Cell\">\n", field,
                       comps == 3 ? "Vector" : "Scalar");
      x += fmt::format("     <DataItem Dimensions=\"{} {} {}{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                       "{}:{}</DataItem>\n    </Attribute>\n",
                       n[2], n[1], n[0], comps == 3 ? " 3" : "", h5, path);
    };
    for (const auto& info : bridge::catalogue(GasFields::direction))
      attr(info.name, info.components, fmt::format("/{}/{}", group, info.name));
    attr("gas_volume_fraction", 1, fmt::format("/{}/gas_volume_fraction", group));
    attr("solid", 1, "/grid/solid");
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  replace_text_file(dir_ / "fields.xmf", x);
}

ProbeWriter::ProbeWriter(const std::filesystem::path& file, std::vector<std::array<double, 3>> points,
                         const FluidSolver& solver, bool append) {
  std::vector<std::string> cols{"time_s"};
  for (std::size_t i = 0; i < points.size(); ++i) {
    cells_.push_back(solver.cell_at(points[i]));
    for (const char* q : {"ux_m_s", "uy_m_s", "uz_m_s", "p_Pa", "T_K", "Y"}) cols.push_back(fmt::format("p{}_{}", i, q));
  }
  csv_ = std::make_unique<CsvWriter>(file, cols, 10, append);
}

void ProbeWriter::write(const FluidSolver& solver) {
  const GasFields f = solver.gas_fields();
  std::vector<double> row{solver.time()};
  for (const std::size_t c : cells_) {
    for (std::size_t d = 0; d < 3; ++d) row.push_back(f.gas_velocity()[3 * c + d]);
    row.push_back(f.gas_pressure()[c]);
    row.push_back(f.gas_temperature()[c]);
    row.push_back(f.vapour_mass_fraction()[c]);
  }
  csv_->write_row(row);
}

OutputSettings read_output_settings(const Params& fluid, double default_interval_s, const Grid& grid) {
  OutputSettings s{default_interval_s, {}};
  if (const auto out = fluid.optional_table("output")) {
    s.interval_s = out->number_or("interval_s", default_interval_s, quantity::duration_s);
    for (const auto& p : out->tables("probe")) {
      const auto x = read_point(p, "position_m");
      if (!grid.contains(x))
        p.fail("position_m", fmt::format("({:g}, {:g}, {:g}) m is outside the grid, which spans {}", x[0], x[1], x[2],
                                         grid.extent()));
      s.probes.push_back(x);
    }
  }
  return s;
}

std::vector<double> balance_row(const StepRecord& r, const StepRecord& before) {
  std::vector<double> row{r.time_s, r.dt_s, r.courant, static_cast<double>(r.momentum_iterations),
                          static_cast<double>(r.pressure_iterations), static_cast<double>(r.scalar_substeps),
                          r.continuity_error};
  append_books(row, r, before);
  return row;
}

}  // namespace kiln::fluid
