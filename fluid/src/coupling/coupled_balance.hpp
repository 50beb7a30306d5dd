#pragma once
// DIR/balance.csv of a coupled run: one row per window (and one at t = 0), every quantity
// cumulative since t = 0 except `stored` (the content now), so each row can be set beside the
// particle side's ledger.csv row of the same time_s:
//   heat_received_J            = heat_to_gas_sent_J         (and vapour, vapour enthalpy, solid volume x time)
//   X_imbalance = X_stored - X_stored(t = 0) - (X_in - X_out + X_wall + X_source)   ~ 0 (rounding)
//   energy_source_J            = heat_received_J + vapour_enthalpy_received_J   (minus what fell into solid cells)
//   vapour_source_kg           = vapour_received_kg                              (minus the same)
#include <array>
#include <filesystem>
#include <string_view>

#include "coupling/exchange.hpp"
#include "kiln/io/csv_writer.hpp"

namespace kiln::fluid::coupling {

inline constexpr std::array<std::string_view, 27> coupled_balance_columns{
    "windows", "time_s", "window_s", "steps", "max_courant",
    "mass_in_kg", "mass_out_kg", "mass_source_kg", "mass_stored_kg", "mass_imbalance_kg",
    "energy_in_J", "energy_out_J", "energy_wall_J", "energy_source_J", "energy_stored_J", "energy_imbalance_J",
    "vapour_in_kg", "vapour_out_kg", "vapour_source_kg", "vapour_stored_kg", "vapour_imbalance_kg",
    "solid_volume_time_received_m3s", "heat_received_J", "vapour_received_kg", "vapour_enthalpy_received_J",
    "heat_in_solid_cells_J", "vapour_in_solid_cells_kg"};

class CoupledBalance {
 public:
  /// `append`: a continued run adds its rows.
  explicit CoupledBalance(const std::filesystem::path& file, bool append = false);
  /// After `windows` windows (0: the initial row); `window_s`, `steps`, `max_courant` of the last one.
  void write(long windows, double window_s, const AdvanceReport& last, const FluidSolver& solver,
             const ReceivedSources& received);
  /// Largest |imbalance| / scale over mass, energy and vapour of the totals, for the closing log line.
  [[nodiscard]] static double worst_relative_imbalance(const FluidSolver& solver, const ReceivedSources& received);

 private:
  CsvWriter csv_;
};

}  // namespace kiln::fluid::coupling
