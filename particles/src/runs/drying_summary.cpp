#include "runs/drying_summary.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace kiln::particles {

MeanStd mean_std(std::span<const double> values, std::span<const std::size_t> members) {
  const std::size_t n = members.size();
  if (n == 0) return {};
  double sum = 0, sum2 = 0;
  for (std::size_t i : members) sum += values[i];
  const double mean = sum / static_cast<double>(n);
  for (std::size_t i : members) sum2 += (values[i] - mean) * (values[i] - mean);
  return {mean, std::sqrt(sum2 / static_cast<double>(n))};
}

std::vector<std::size_t> present_particles(const ThermalCore& core) {
  std::vector<std::size_t> members;
  members.reserve(core.size());
  for (std::size_t i = 0; i < core.size(); ++i)
    if (!core.evaporated(i)) members.push_back(i);
  return members;
}

double wet_basis(const ThermalCore& core, std::size_t i) {
  if (!core.has_drying()) return 0.0;
  const double m = core.moisture_kg()[i];
  const double total = m + core.dry_mass_kg()[i];
  return total > 0 ? m / total : 0.0;
}

DryingSummary::DryingSummary(const std::filesystem::path& dir, bool append)
    : csv_(dir / "summary.csv",
           std::vector<std::string>{"time_s", "T_mean_K", "T_std_K", "moisture_wb_mean", "moisture_wb_std",
                                    "drying_rate_kg_per_s", "n_wet_surface", "n_receding_core", "n_dry",
                                    "gas_temperature_K", "gas_vapour_mass_fraction"},
           10, append) {}

void DryingSummary::write(double t, const ThermalCore& core, const GasSample& gas, double evaporated_kg,
                          double interval) {
  const std::size_t n = core.size();
  std::vector<double> wb(n);
  for (std::size_t i = 0; i < n; ++i) wb[i] = wet_basis(core, i);
  const auto present = present_particles(core);
  const auto T = mean_std(core.temperature_K(), present);
  const auto X = mean_std(wb, present);
  std::array<double, 3> regimes{0, 0, 0};
  for (std::size_t i : present) regimes[static_cast<std::size_t>(core.regime(i))] += 1;
  const double rate = interval > 0 ? evaporated_kg / interval : 0.0;
  const std::array<double, 11> row{t,    T.mean, T.std, X.mean, X.std, rate, regimes[0], regimes[1], regimes[2],
                                   gas.temperature_K, gas.vapour_mass_fraction};
  csv_.write_row(row);
}

ParticleSeries::ParticleSeries(const std::filesystem::path& dir, const ThermalCore& core, bool series,
                               std::size_t stride, bool append)
    : file_(append ? h5::File::open_write(dir / "particles.h5") : h5::File::create(dir / "particles.h5")),
      stride_(stride) {
  if (append) {
    reopen(core);
    return;
  }
  const auto& root = file_.root();
  root.set_attribute("producer", std::string_view("kiln-particles " KILN_VERSION));
  time_ = std::make_unique<h5::GrowingTable>(root, "time_s", 1, "s");
  gas_ = std::make_unique<h5::GrowingTable>(root, "gas_temperature_and_vapour", 2, "K, kg/kg");
  const std::size_t n = core.size();
  tracked_ = series ? (n + stride_ - 1) / stride_ : 0;
  std::vector<double> d, ms;
  for (std::size_t i = 0; i < n; i += stride_) {
    d.push_back(core.diameter_m()[i]);
    ms.push_back(core.dry_mass_kg()[i]);
  }
  const auto particles = root.create_group("particles");
  particles.write("initial_diameter_m", d, {d.size()}, "m");
  particles.write("dry_mass_kg", ms, {ms.size()}, "kg");
  particles.set_attribute("stride", static_cast<std::int64_t>(stride_));
  if (tracked_ == 0) return;
  const auto group = root.create_group("series");
  group.set_attribute("layout", std::string_view("rows: output times (time_s), columns: particles"));
  temperature_ = std::make_unique<h5::GrowingTable>(group, "temperature_K", tracked_, "K");
  diameter_ = std::make_unique<h5::GrowingTable>(group, "diameter_m", tracked_, "m");
  if (!core.has_drying()) return;
  moisture_ = std::make_unique<h5::GrowingTable>(group, "moisture_kg", tracked_, "kg");
  moisture_wb_ = std::make_unique<h5::GrowingTable>(group, "moisture_wet_basis", tracked_, "kg/kg");
  regime_ = std::make_unique<h5::GrowingTable>(group, "regime", tracked_, "0 wet surface, 1 receding core, 2 dry, 3 evaporated");
}

void ParticleSeries::reopen(const ThermalCore& core) {
  const auto& root = file_.root();
  auto open = [](const h5::Group& g, const char* name) {
    return std::make_unique<h5::GrowingTable>(h5::GrowingTable::open(g, name));
  };
  time_ = open(root, "time_s");
  gas_ = open(root, "gas_temperature_and_vapour");
  if (!root.has("series")) return;
  const auto group = root.open_group("series");
  temperature_ = open(group, "temperature_K");
  tracked_ = temperature_->columns();
  if (group.has("diameter_m")) diameter_ = open(group, "diameter_m");  // (files of runs before it was written)
  if (!core.has_drying()) return;
  moisture_ = open(group, "moisture_kg");
  moisture_wb_ = open(group, "moisture_wet_basis");
  regime_ = open(group, "regime");
}

void ParticleSeries::write(double t, const ThermalCore& core, const GasSample& gas) {
  std::uintmax_t bytes = 0;
  for (const auto* table : {time_.get(), gas_.get(), temperature_.get(), diameter_.get(), moisture_.get(),
                            moisture_wb_.get(), regime_.get()})
    if (table) bytes += table->next_append_bytes();
  file_.reserve(bytes);
  const std::array<double, 1> time{t};
  time_->append(time);
  const std::array<double, 2> g{gas.temperature_K, gas.vapour_mass_fraction};
  gas_->append(g);
  if (tracked_ > 0) {
    std::vector<double> row(tracked_);
    auto fill = [&](auto value) {
      for (std::size_t k = 0, i = 0; k < tracked_; ++k, i += stride_)
        row[k] = i < core.size() ? value(i) : std::numeric_limits<double>::quiet_NaN();
    };
    fill([&](std::size_t i) { return core.temperature_K()[i]; });
    temperature_->append(row);
    if (diameter_) {
      fill([&](std::size_t i) { return core.diameter_m()[i]; });
      diameter_->append(row);
    }
    if (core.has_drying()) {
      fill([&](std::size_t i) { return core.moisture_kg()[i]; });
      moisture_->append(row);
      fill([&](std::size_t i) { return wet_basis(core, i); });
      moisture_wb_->append(row);
      fill([&](std::size_t i) { return static_cast<double>(core.regime(i)); });
      regime_->append(row);
    }
  }
  file_.flush();
}

void ParticleSeries::write_positions(std::span<const double> xyz) {
  std::vector<double> tracked;
  for (std::size_t i = 0; 3 * i + 2 < xyz.size(); i += stride_) tracked.insert(tracked.end(), &xyz[3 * i], &xyz[3 * i] + 3);
  file_.reserve(tracked.size() * sizeof(double));
  file_.root().open_group("particles").write("position_m", tracked, {tracked.size() / 3, 3}, "m");
  file_.flush();
}

}  // namespace kiln::particles
