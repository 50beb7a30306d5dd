#include "coupling/coupled_outputs.hpp"

namespace kiln::fluid::coupling {

CoupledOutputs::CoupledOutputs(const RunOptions& o, const FluidSolver& solver, const OutputSettings& s, bool append)
    : fields_(o.output_dir, solver.cells(), append), balance_(o.output_dir / "balance.csv", append),
      interval_(s.interval_s), next_(s.interval_s) {
  if (!s.probes.empty()) probes_ = std::make_unique<ProbeWriter>(o.output_dir / "probes.csv", s.probes, solver, append);
}

void CoupledOutputs::continue_at(const std::vector<double>& saved) {
  next_ = saved.at(0);
  last_ = saved.at(1);
}

void CoupledOutputs::initial(const FluidSolver& solver, const ReceivedSources& none) {
  balance_.write(0, 0.0, {}, solver, none);
  snapshot(solver);
  if (probes_) probes_->write(solver);
}

void CoupledOutputs::window(long windows, double dT, const AdvanceReport& rep, const FluidSolver& solver,
                            const ReceivedSources& received) {
  balance_.write(windows, dT, rep, solver, received);
  if (probes_) probes_->write(solver);
  if (solver.time() >= next_ * (1.0 - 1e-12)) {
    snapshot(solver);
    while (next_ <= solver.time() * (1.0 + 1e-12)) next_ += interval_;
  }
}

void CoupledOutputs::finish(const FluidSolver& solver) {
  if (fields_.snapshots() > 0 && last_ < solver.time()) snapshot(solver);
}

void CoupledOutputs::snapshot(const FluidSolver& solver) {
  fields_.write(solver);
  last_ = solver.time();
}

}  // namespace kiln::fluid::coupling
