#include "standalone/drying_output.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace kiln::particles {

namespace {

struct MeanStd {
  double mean = 0, std = 0;
};

template <class F>
MeanStd mean_std(std::size_t n, F value) {
  if (n == 0) return {};
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < n; ++i) sum += value(i);
  const double mean = sum / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) sum2 += (value(i) - mean) * (value(i) - mean);
  return {mean, std::sqrt(sum2 / static_cast<double>(n))};
}

double wet_basis(const ThermalCore& core, std::size_t i) {
  if (!core.has_drying()) return 0.0;
  const double m = core.moisture_kg()[i];
  const double total = m + core.dry_mass_kg()[i];
  return total > 0 ? m / total : 0.0;
}

}  // namespace

DryingOutputSettings DryingOutputSettings::from_scene(const SceneFile& scene) {
  DryingOutputSettings s;
  if (auto t = scene.optional_table("particle_output")) {
    s.particle_series = t->boolean_or("particle_series", true);
    s.stride = static_cast<std::size_t>(t->integer_or("particle_stride", 1, Range::at_least(1)));
    t->reject_unread_keys();
  }
  return s;
}

DryingOutput::DryingOutput(const std::filesystem::path& dir, const ThermalCore& core, DryingOutputSettings settings)
    : settings_(settings), file_(h5::File::create(dir / "particles.h5")) {
  const auto& root = file_.root();
  root.set_attribute("producer", std::string_view("kiln-particles " KILN_VERSION));
  time_ = std::make_unique<h5::GrowingTable>(root, "time_s", 1, "s");
  gas_ = std::make_unique<h5::GrowingTable>(root, "gas_temperature_and_vapour", 2, "K, kg/kg");
  const std::size_t n = core.size();
  tracked_ = settings_.particle_series ? (n + settings_.stride - 1) / settings_.stride : 0;
  std::vector<double> d, ms;
  for (std::size_t i = 0; i < n; i += settings_.stride) {
    d.push_back(core.diameter_m()[i]);
    ms.push_back(core.dry_mass_kg()[i]);
  }
  const auto particles = root.create_group("particles");
  particles.write("initial_diameter_m", d, {d.size()}, "m");
  particles.write("dry_mass_kg", ms, {ms.size()}, "kg");
  particles.set_attribute("stride", static_cast<std::int64_t>(settings_.stride));
  if (tracked_ > 0) {
    const auto series = root.create_group("series");
    series.set_attribute("layout", std::string_view("rows: output times (time_s), columns: particles"));
    temperature_ = std::make_unique<h5::GrowingTable>(series, "temperature_K", tracked_, "K");
    if (core.has_drying()) {
      moisture_ = std::make_unique<h5::GrowingTable>(series, "moisture_kg", tracked_, "kg");
      moisture_wb_ = std::make_unique<h5::GrowingTable>(series, "moisture_wet_basis", tracked_, "kg/kg");
      regime_ = std::make_unique<h5::GrowingTable>(series, "regime", tracked_, "0 wet surface, 1 receding core, 2 dry");
    }
  }
  summary_ = std::make_unique<CsvWriter>(
      dir / "summary.csv",
      std::vector<std::string>{"time_s", "T_mean_K", "T_std_K", "moisture_wb_mean", "moisture_wb_std",
                               "drying_rate_kg_per_s", "n_wet_surface", "n_receding_core", "n_dry", "gas_temperature_K",
                               "gas_vapour_mass_fraction"});
  ledger_ = std::make_unique<CsvWriter>(
      dir / "ledger.csv",
      std::vector<std::string>{"time_s", "particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J",
                               "vapour_enthalpy_J", "energy_residual_J", "water_lost_kg", "vapour_released_kg",
                               "water_residual_kg"});
}

void DryingOutput::write_series(const ThermalCore& core) {
  if (tracked_ == 0) return;
  std::vector<double> row(tracked_);
  auto fill = [&](auto value) {
    for (std::size_t k = 0, i = 0; k < tracked_; ++k, i += settings_.stride) row[k] = i < core.size() ? value(i) : std::numeric_limits<double>::quiet_NaN();
  };
  fill([&](std::size_t i) { return core.temperature_K()[i]; });
  temperature_->append(row);
  if (!core.has_drying()) return;
  fill([&](std::size_t i) { return core.moisture_kg()[i]; });
  moisture_->append(row);
  fill([&](std::size_t i) { return wet_basis(core, i); });
  moisture_wb_->append(row);
  fill([&](std::size_t i) { return static_cast<double>(core.regime(i)); });
  regime_->append(row);
}

void DryingOutput::write(double t, const ThermalCore& core, const GasSample& gas, double evaporated_kg, double interval,
                         const ThermalLedger& ledger) {
  const std::size_t n = core.size();
  const auto T = mean_std(n, [&](std::size_t i) { return core.temperature_K()[i]; });
  const auto X = mean_std(n, [&](std::size_t i) { return wet_basis(core, i); });
  std::array<double, 3> regimes{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) regimes[static_cast<std::size_t>(core.regime(i))] += 1;
  const double rate = interval > 0 ? evaporated_kg / interval : 0.0;
  const std::array<double, 11> summary{t,    T.mean, T.std, X.mean, X.std, rate, regimes[0], regimes[1], regimes[2],
                                       gas.temperature_K, gas.vapour_mass_fraction};
  summary_->write_row(summary);
  const auto c = ledger.close(core);
  const std::array<double, 9> books{t, c.energy_change_J, ledger.heat_from_gas_J(), ledger.external_heat_J(),
                                    ledger.vapour_enthalpy_J(), c.energy_change_J - c.energy_exchanged_J,
                                    c.water_change_kg, c.water_evaporated_kg, c.water_change_kg - c.water_evaporated_kg};
  ledger_->write_row(books);
  const std::array<double, 1> time{t};
  time_->append(time);
  const std::array<double, 2> g{gas.temperature_K, gas.vapour_mass_fraction};
  gas_->append(g);
  write_series(core);
  file_.flush();
}

}  // namespace kiln::particles
