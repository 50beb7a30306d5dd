#include "coupling/coupled_balance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kiln::fluid::coupling {

CoupledBalance::CoupledBalance(const std::filesystem::path& file, bool append)
    : csv_(file, {coupled_balance_columns.begin(), coupled_balance_columns.end()}, 17, append) {}

void CoupledBalance::write(long windows, double window_s, const AdvanceReport& last, const FluidSolver& solver,
                           const ReceivedSources& received) {
  const StepRecord& tot = solver.totals();
  const StepRecord& start = solver.initial();
  std::vector<double> row{static_cast<double>(windows), solver.time(), window_s, static_cast<double>(last.steps),
                          last.max_courant};
  append_books(row, tot, start);
  const auto& a = received.all;
  row.insert(row.end(), {a.volume_time_m3s, a.heat_J, a.vapour_kg, a.vapour_enthalpy_J,
                         received.solid_cells.heat_J + received.solid_cells.vapour_enthalpy_J,
                         received.solid_cells.vapour_kg});
  csv_.write_row(row);
}

double CoupledBalance::worst_relative_imbalance(const FluidSolver& solver, const ReceivedSources& received) {
  const StepRecord& tot = solver.totals();
  const StepRecord& start = solver.initial();
  double worst = 0.0;
  auto check = [&](const QuantityBalance& q, const QuantityBalance& q0, double exchanged) {
    const double scale = std::max({std::abs(q0.stored), std::abs(q.stored), q.in, q.out, std::abs(q.wall),
                                   std::abs(q.source), std::abs(exchanged)});
    if (scale > 0.0) worst = std::max(worst, std::abs(q.imbalance(q0.stored)) / scale);
  };
  check(tot.mass, start.mass, 0.0);
  check(tot.energy, start.energy, received.all.heat_J + received.all.vapour_enthalpy_J);
  check(tot.vapour, start.vapour, received.all.vapour_kg);
  return worst;
}

}  // namespace kiln::fluid::coupling
