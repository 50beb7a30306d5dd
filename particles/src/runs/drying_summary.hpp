#pragma once
// The pieces of a drying run's results that every run mode shares: summary.csv rows (means,
// spreads, drying rate, regime counts) and particles.h5 per-particle series of a fixed population.
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "kiln/io/csv_writer.hpp"
#include "kiln/io/hdf5.hpp"
#include "thermal/gas_sample.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

struct MeanStd {
  double mean = 0, std = 0;
};

/// Mean and (population) standard deviation of values[i] over the indices i in `members`; 0 and 0
/// when `members` is empty.
MeanStd mean_std(std::span<const double> values, std::span<const std::size_t> members);
/// Indices of the particles that have not evaporated (ThermalCore::evaporated), in order.
std::vector<std::size_t> present_particles(const ThermalCore& core);
/// Moisture of particle i on wet basis (0 without a drying model).
double wet_basis(const ThermalCore& core, std::size_t i);

/// DIR/summary.csv: time_s, T_mean_K, T_std_K, moisture_wb_mean, moisture_wb_std, drying_rate_kg_per_s,
/// n_wet_surface, n_receding_core, n_dry, gas_temperature_K, gas_vapour_mass_fraction. Means, spreads
/// and counts are over the particles present (evaporated droplets are gone); a row without any
/// (all three counts 0) has 0 for the means and spreads.
class DryingSummary {
 public:
  /// `append`: a continued run adds its rows.
  explicit DryingSummary(const std::filesystem::path& dir, bool append = false);
  /// `evaporated_kg` since the previous row, over `interval_s`; `gas` is the gas shown beside the row.
  void write(double t_s, const ThermalCore& core, const GasSample& gas, double evaporated_kg, double interval_s);

 private:
  CsvWriter csv_;
};

/// DIR/particles.h5 time series of a population that neither grows nor shrinks.
class ParticleSeries {
 public:
  /// `append`: a continued run opens the file and adds its rows to the series.
  ParticleSeries(const std::filesystem::path& dir, const ThermalCore& core, bool series, std::size_t stride,
                 bool append = false);
  void write(double t_s, const ThermalCore& core, const GasSample& gas);
  /// The positions of fixed particles (x, y, z of every particle): /particles/position_m [tracked, 3],
  /// so that the run's XDMF index can place the series (cases/runner/run_xdmf.py).
  void write_positions(std::span<const double> xyz);

 private:
  void reopen(const ThermalCore& core);
  h5::File file_;
  std::unique_ptr<h5::GrowingTable> time_, gas_, temperature_, diameter_, moisture_, moisture_wb_, regime_;
  std::size_t stride_ = 1, tracked_ = 0;
};

}  // namespace kiln::particles
