#include "support/scripted_controller.hpp"

#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coupling/coupled_run.hpp"
#include "kiln/bridge/fields.hpp"
#include "support/cases.hpp"
#include "kiln/testing/run_table.hpp"

namespace kiln::fluid::testing {

void drive(bridge::Controller& c, const Script& s) {
  const bool parallel = c.schema().scheme == bridge::Scheme::parallel;
  auto sources = [&](int k, const bridge::Fields* gas) {
    bridge::Outbox out = c.outbox();
    if (s.sources) s.sources(k, gas, out);
    return out;
  };
  bridge::Outbox pending;
  if (parallel) pending = sources(-1, nullptr);
  for (int k = 0; k < s.windows; ++k) {
    c.begin_window({static_cast<std::uint64_t>(k), k * s.window_s, s.window_s, 0});
    if (parallel) c.send(std::move(pending));
    const bridge::Fields gas = c.receive();
    if (s.observe) s.observe(k, gas);
    if (parallel) pending = sources(k, &gas);
    else c.send(sources(k, &gas));
  }
  c.finish();
}

void fill(bridge::Outbox& out, std::string_view name, double value) {
  if (!out.has(name)) return;
  for (double& v : out[name]) v = value;
}

bridge::FieldOffer particle_like_offer(bool drag, bool heat, bool drying) {
  bridge::FieldOffer o;
  auto write = [&](std::string_view n) { o.writes.push_back(bridge::catalogue_field(n)); };
  auto read = [&](std::string_view n, bridge::Need need = bridge::Need::required) {
    o.reads.push_back({bridge::catalogue_field(n), need});
  };
  write("solid_volume_fraction");
  if (drag) write("drag_coefficient"), write("drag_momentum_explicit");
  if (heat) write("heat_source");
  if (drying) write("vapour_source"), write("vapour_enthalpy_source");
  read("gas_velocity");
  if (drag) read("gas_density"), read("gas_viscosity");
  if (heat || drying) read("gas_temperature"), read("gas_pressure", bridge::Need::optional);
  if (drying) read("vapour_mass_fraction");
  return o;
}

std::string closed_box_scene(std::string_view scheme) {
  return kiln::testing::run_table("coupled", 0.5, 0.1) + fmt::format(R"(
[coupling]
scheme = "{scheme}"
{grid}{gas}heat_capacity_J_kgK = 1006.0
[fluid.initial]
temperature_K = 300.0
vapour_mass_fraction = 0.01
{bc}[fluid.output]
interval_s = 0.2
)",
                     fmt::arg("scheme", scheme), fmt::arg("bc", all_sides(wall)),
                     fmt::arg("grid", grid({0.1, 0.1, 0.1}, {4, 4, 4})), fmt::arg("gas", constant_gas(1.2, 1.8e-5)));
}

std::filesystem::path write_scene(const std::filesystem::path& dir, const std::string& text) {
  const auto p = dir / "scene.toml";
  std::ofstream(p) << text;
  return p;
}

FluidThread::FluidThread(const std::filesystem::path& scene, const std::filesystem::path& out)
    : options_{scene, out, false, {}} {
  thread_ = std::thread([this] {
    try {
      code_ = run_coupled(SceneFile::load(options_.scene_file), options_);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  });
}

FluidThread::~FluidThread() {
  if (thread_.joinable()) thread_.join();
}

int FluidThread::join() {
  if (thread_.joinable()) thread_.join();
  return error_.empty() ? code_ : -1;
}

double Table::at(std::size_t row, std::string_view column) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return rows.at(row).at(i);
  throw std::out_of_range("no column " + std::string(column));
}

Table read_csv(const std::filesystem::path& file) {
  Table t;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return t;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string v; std::getline(ss, v, ',');) row.push_back(std::stod(v));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace kiln::fluid::testing
