// kiln_bridge_ledger_append: a fluid code's balance.csv in the columns the runner's cross-process
// ledger reads (cases/runner/coupled_ledger.py; kiln-fluid writes the same in coupled runs).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>

#include "c_api/handle.hpp"

namespace {

constexpr const char* ledger_header =
    "windows,time_s,window_s,steps,"
    "mass_in_kg,mass_out_kg,mass_source_kg,mass_stored_kg,mass_imbalance_kg,"
    "energy_in_J,energy_out_J,energy_wall_J,energy_source_J,energy_stored_J,energy_imbalance_J,"
    "vapour_in_kg,vapour_out_kg,vapour_source_kg,vapour_stored_kg,vapour_imbalance_kg,"
    "solid_volume_time_received_m3s,heat_received_J,vapour_received_kg,vapour_enthalpy_received_J,"
    "heat_in_solid_cells_J,vapour_in_solid_cells_kg";

/// What the gas holds now beyond what it held at t = 0 and everything that crossed its boundary.
double imbalance(const kiln_bridge_books& b) {
  return b.stored - b.stored_at_start - (b.in - b.out + b.wall + b.source);
}

std::string books(const kiln_bridge_books& b, bool with_wall) {
  return with_wall ? fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", b.in, b.out, b.wall, b.source, b.stored,
                                 imbalance(b))
                   : fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", b.in, b.out, b.source, b.stored, imbalance(b));
}

/// The row before the first window: the gas content at the start, nothing through yet (the ledger
/// measures every change from it).
kiln_bridge_ledger_row start_row(const kiln_bridge_ledger_row& first) {
  kiln_bridge_ledger_row r{};
  r.windows = first.windows > 0 ? first.windows - 1 : 0;
  r.time_s = first.time_s - first.window_s;
  r.window_s = 0.0;
  for (auto [books, from] : {std::pair{&r.mass, &first.mass}, {&r.energy, &first.energy}, {&r.vapour, &first.vapour}})
    books->stored = books->stored_at_start = from->stored_at_start;
  return r;
}

std::string csv_row(const kiln_bridge_ledger_row& r) {
  return fmt::format("{},{:.17g},{:.17g},{},", r.windows, r.time_s, r.window_s, r.steps) + books(r.mass, false) + "," +
         books(r.energy, true) + "," + books(r.vapour, false) +
         fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", r.solid_volume_time_received_m3s,
                     r.heat_received_J, r.vapour_received_kg, r.vapour_enthalpy_received_J, r.heat_in_solid_cells_J,
                     r.vapour_in_solid_cells_kg);
}

void require_finite(const kiln_bridge_ledger_row& r) {
  const double* first = &r.time_s;
  for (const double v : {r.time_s, r.window_s, r.mass.in, r.mass.out, r.mass.source, r.mass.stored, r.energy.in,
                         r.energy.out, r.energy.wall, r.energy.source, r.energy.stored, r.vapour.in, r.vapour.out,
                         r.vapour.source, r.vapour.stored, r.solid_volume_time_received_m3s, r.heat_received_J,
                         r.vapour_received_kg, r.vapour_enthalpy_received_J, r.heat_in_solid_cells_J,
                         r.vapour_in_solid_cells_kg})
    if (!std::isfinite(v))
      throw std::invalid_argument(fmt::format("kiln_bridge_ledger_append: a value of the row at t = {} s is not finite "
                                              "(the books would hide it)", *first));
}

}  // namespace

extern "C" kiln_bridge_status kiln_bridge_ledger_append(kiln_bridge_t* h, const char* run_folder,
                                                        const kiln_bridge_ledger_row* row) {
  using namespace kiln::bridge::c_api;
  if (!h) return KILN_BRIDGE_INVALID_ARGUMENT;
  try {  // not through guarded(): a code may write its books after the session ended
    if (!run_folder || !row) throw std::invalid_argument("kiln_bridge_ledger_append: run_folder and row must not be NULL");
    require_finite(*row);
    const auto file = (std::filesystem::path(run_folder) / "balance.csv").string();
    const bool first = h->ledgers_started.insert(file).second;
    std::ofstream out(file, first ? std::ios::trunc : std::ios::app);
    if (first) out << ledger_header << "\n" << csv_row(start_row(*row));
    out << csv_row(*row);
    if (!out.flush()) throw std::runtime_error(fmt::format("kiln_bridge_ledger_append: cannot write '{}'", file));
    h->exit_status = 0;
    return KILN_BRIDGE_OK;
  } catch (const std::invalid_argument& e) {
    return fail(h, KILN_BRIDGE_INVALID_ARGUMENT, e.what(), 1);
  } catch (const std::exception& e) {
    return fail(h, KILN_BRIDGE_LOCAL_FAILURE, e.what(), 64 + KILN_BRIDGE_LOCAL_FAILURE);
  }
}
