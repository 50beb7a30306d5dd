#pragma once
// The files of a coupled fluid run: field snapshots at the output interval (fields.h5, fields.xmf),
// probes (probes.csv) and the balance row (balance.csv) every window.
#include <memory>
#include <vector>

#include "coupling/coupled_balance.hpp"
#include "output/field_writer.hpp"
#include "output/run.hpp"

namespace kiln::fluid::coupling {

class CoupledOutputs {
 public:
  /// `append`: a continued run adds to the files of the run it continues (then continue_at()).
  CoupledOutputs(const RunOptions& o, const FluidSolver& solver, const OutputSettings& s, bool append);
  /// The snapshot bookkeeping, for restart files: next snapshot time and last snapshot time.
  [[nodiscard]] std::vector<double> saved() const { return {next_, last_}; }
  void continue_at(const std::vector<double>& saved);
  /// The row and snapshot at t = 0.
  void initial(const FluidSolver& solver, const ReceivedSources& none);
  /// After `windows` windows: the balance row and probes, a snapshot when one is due.
  void window(long windows, double dT, const AdvanceReport& rep, const FluidSolver& solver,
              const ReceivedSources& received);
  /// The last state, unless it was just written.
  void finish(const FluidSolver& solver);

 private:
  void snapshot(const FluidSolver& solver);
  FieldWriter fields_;
  CoupledBalance balance_;
  std::unique_ptr<ProbeWriter> probes_;
  double interval_, next_, last_ = -1.0;
};

}  // namespace kiln::fluid::coupling
