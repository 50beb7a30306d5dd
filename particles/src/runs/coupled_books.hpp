#pragma once
// The particle side's books of a coupled run: DIR/ledger.csv (one row per window, cumulative) and
// DIR/zones.csv (per [[zones]] box at each output time). They check that
//  - the particles' enthalpy and water changed by exactly what they exchanged (ThermalLedger), and
//  - what the cells received (reconstructed from the values sent) equals what the particles exchanged
//    in the windows whose sources were sent: volume x time, drag impulse, heat, vapour, its enthalpy.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/exchange_fields.hpp"
#include "kiln/io/csv_writer.hpp"
#include "kiln/io/restart_io.hpp"
#include "kiln/io/text_file.hpp"
#include "kiln/numerics/compensated_sum.hpp"
#include "runs/coupled_particles.hpp"
#include "runs/thermal_ledger.hpp"

namespace kiln::particles {

/// Outlet totals (all outlets together) for the books.
struct OutletTotals {
  double count = 0, mass_kg = 0, water_kg = 0, enthalpy_J = 0;
};

/// The totals as a list of numbers and back (restart files).
[[nodiscard]] std::vector<double> to_values(const coupling::ParticleTotals& t);
[[nodiscard]] std::vector<double> to_values(const coupling::SentTotals& t);
void from_values(const std::vector<double>& v, coupling::ParticleTotals& t);
void from_values(const std::vector<double>& v, coupling::SentTotals& t);

class CoupledBooks {
 public:
  /// `append`: a continued run adds its rows to ledger.csv and zones.csv (then restore() the totals).
  CoupledBooks(const std::filesystem::path& dir, const ThermalCore* core, std::vector<Zone> zones, bool append = false);

  [[nodiscard]] ThermalLedger* thermal() noexcept { return thermal_ ? &*thermal_ : nullptr; }
  /// The window just computed: what the particles exchanged (and, with a thermal core, the thermal
  /// books; `contact_heat_gross_J` as ThermalLedger::add_window takes it).
  void add_window(const coupling::ParticleTotals& exchanged, const ThermalCore* core, double contact_heat_gross_J = 0.0);
  /// Sources of one window were sent (serial: the window just computed; parallel: the previous one).
  void add_sent(const coupling::SentTotals& sent, const coupling::ParticleTotals& exchanged_in_that_window);
  /// Evaporation per particle of the last window, booked to the zone each particle is in now.
  void add_zone_vapour(const std::vector<Vec3>& x, const ThermalCore& core);

  void write_ledger_row(double t_s, const ThermalCore* core, double wall_heat_out_J, const OutletTotals& outlets);
  void write_zones(double t_s, const std::vector<Vec3>& x, const ThermalCore& core, double interval_s);

  /// Every book: the particles' energy and water (and, given `walls_gave_J`, the wall heat;
  /// ThermalLedger::close), then each quantity between particles and cells.
  [[nodiscard]] std::vector<Book> books(const ThermalCore* core, std::optional<double> walls_gave_J = {}) const;
  /// "" when every book closes to `tolerance` relative, else which book leaks, naming its terms.
  [[nodiscard]] std::string verdict(const ThermalCore* core, double tolerance, std::optional<double> walls_gave_J = {}) const;
  [[nodiscard]] std::string closure_summary(const ThermalCore* core, std::optional<double> walls_gave_J = {}) const;

  /// Every cumulative total, for restart files, so that the books keep closing across a restart.
  [[nodiscard]] restart::Arrays saved() const;
  void restore(const restart::Arrays& saved);

 private:
  std::optional<ThermalLedger> thermal_;
  coupling::ParticleTotals exchanged_;   // all windows computed
  coupling::ParticleTotals delivered_;   // windows whose sources were sent
  coupling::SentTotals sent_;
  std::vector<CompensatedSum> exchanged_sums_, delivered_sums_, sent_sums_;  // behind the three, member by member
  std::unique_ptr<CsvWriter> ledger_;
  std::vector<Zone> zones_;
  std::vector<double> zone_vapour_kg_;
  std::unique_ptr<TextFile> zones_csv_;
};

}  // namespace kiln::particles
