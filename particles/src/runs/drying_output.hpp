#pragma once
// Results of a prescribed-gas run's particles: DIR/particles.h5 (per-particle time series, units as
// attributes), DIR/summary.csv (means, spreads, drying rate and regime counts per output time) and
// DIR/ledger.csv (energy and water books). Each row is flushed, so a stopped run keeps its rows.
#include <filesystem>
#include <memory>

#include "kiln/io/csv_writer.hpp"
#include "kiln/scene/scene_file.hpp"
#include "runs/drying_summary.hpp"
#include "runs/thermal_ledger.hpp"
#include "thermal/gas_sample.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

struct DryingOutputSettings {
  bool particle_series = true;  // [particle_output] particle_series: write every particle's history
  std::size_t stride = 1;       // [particle_output] particle_stride: every n-th particle only

  static DryingOutputSettings from_scene(const SceneFile& scene);
};

class DryingOutput {
 public:
  DryingOutput(const std::filesystem::path& dir, const ThermalCore& core, DryingOutputSettings settings);
  /// Writes one output time. `water_evaporated_kg` is what evaporated since the previous write.
  void write(double t_s, const ThermalCore& core, const GasSample& gas, double water_evaporated_kg,
             double interval_s, const ThermalLedger& ledger);

 private:
  ParticleSeries series_;
  DryingSummary summary_;
  CsvWriter ledger_;
};

}  // namespace kiln::particles
