#pragma once
// Results of a standalone fluid run: field snapshots in HDF5 with an XDMF index ParaView opens,
// point probes and the per-step balance ledger as CSV.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kiln/io/csv_writer.hpp"
#include "kiln/io/hdf5.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

class FieldWriter {
 public:
  /// Creates DIR/fields.h5 and DIR/fields.xmf; with `append` (a continued run) opens the existing
  /// file and numbers its snapshots on from the last one there.
  FieldWriter(const std::filesystem::path& dir, const CartesianBlock& block, bool append = false);
  /// Appends one snapshot of every gas field plus the gas volume fraction.
  void write(const FluidSolver& solver);
  [[nodiscard]] int snapshots() const { return static_cast<int>(times_.size()); }

 private:
  void write_xdmf() const;
  std::filesystem::path dir_;
  CartesianBlock block_;
  h5::File file_;
  std::vector<double> times_;
  std::vector<std::string> groups_;
};

/// One CSV row per call: time, then u_x u_y u_z p T Y at each probe's nearest cell.
class ProbeWriter {
 public:
  ProbeWriter(const std::filesystem::path& file, std::vector<std::array<double, 3>> points, const FluidSolver& solver,
              bool append = false);
  void write(const FluidSolver& solver);

 private:
  std::vector<std::size_t> cells_;
  std::unique_ptr<CsvWriter> csv_;
};

/// [fluid.output]: snapshot interval and probe points (shared by the prescribed and coupled runs).
struct OutputSettings {
  double interval_s = 0.0;
  std::vector<std::array<double, 3>> probes;
};
/// Refuses a probe outside the grid.
OutputSettings read_output_settings(const Params& fluid, double default_interval_s, const Grid& grid);

/// The balance ledger row of one step, in the order of balance_columns.
std::vector<double> balance_row(const StepRecord& r, const StepRecord& before);

}  // namespace kiln::fluid
