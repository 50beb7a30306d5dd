#pragma once
// The books of the particles' energy and water: what they hold, what they exchanged in each window
// and what left with removed particles. close() compares the change of holdings with the sum of
// the exchanges; the residual is what leaked. With contact heat a third book compares the heat the
// particles received through contacts with what the walls gave (pair contacts cancel).
//
// The closure measure (issue 13, item 4): every total is a compensated sum (kiln/numerics), so a
// total of 1e7 particles over 1e9 windows is as exact as one of a single particle; and a book's
// relative residual refers to everything it holds and moves: the holdings at the start and now
// (sum of |H_i|, of m_i: their round-off is that of each particle's state), what left, and the
// gross flows (the sum over windows and particles of |each term|). A correct run's round-off then
// stays near 1e-15 whatever the particle count, window count and window length (a 1e-9 s window
// moves less energy than the last bit of what the particles hold).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kiln/numerics/compensated_sum.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

/// One conservation check: a change of holdings against the sum of the signed flows that must make
/// it up, each named, with the scale its relative residual refers to.
struct Book {
  struct Term {
    std::string name;
    double value = 0;  // signed: what it adds to the change
  };
  std::string name;    // "particle energy"
  std::string unit;    // "J"
  std::string change_name;
  double change = 0;
  std::vector<Term> terms;
  double scale = 0;    // what the relative residual refers to (holdings and gross flows, see above)

  [[nodiscard]] double exchanged() const;  // sum of the terms
  [[nodiscard]] double residual() const { return change - exchanged(); }
  [[nodiscard]] double relative_residual() const;
  /// "" when the book closes to `tolerance`, else one sentence naming every term and its value.
  [[nodiscard]] std::string leak(double tolerance) const;
};

/// The leak sentences of the books that do not close to `tolerance`, joined by "; " ("" when all close).
[[nodiscard]] std::string leaks(std::span<const Book> books, double tolerance);

struct LedgerClosure {
  double energy_change_J = 0;         // particle enthalpy now - at start (+ what left)
  double energy_exchanged_J = 0;      // heat from gas + external heat - vapour enthalpy
  double water_change_kg = 0;         // particle water at start - now (- what left)
  double water_evaporated_kg = 0;     // sum of the windows' vapour released
  double held_enthalpy_J = 0, held_water_kg = 0;  // what the particles hold now
  std::vector<Book> books;            // energy, water and (given the walls' heat) wall heat
  [[nodiscard]] double energy_relative_residual() const;
  [[nodiscard]] double water_relative_residual() const;
  /// "" when every book closes to `tolerance`, else which book leaks, with each of its terms.
  [[nodiscard]] std::string verdict(double tolerance) const;
};

class ThermalLedger {
 public:
  explicit ThermalLedger(const ThermalCore& core);
  /// The window just computed; `contact_heat_gross_J`: the sum of |heat| through every contact in it
  /// (DemSystem::take_contact_heat_gross_J), the scale of the wall heat book.
  void add_window(const ThermalCore& core, double contact_heat_gross_J = 0.0);
  /// Books particle i before it is removed (outlets): its enthalpy and water leave the particles,
  /// with the contact heat it received in the window so far (DemSystem::pending_heat_J), which the
  /// thermal core never saw.
  void record_removal(const ThermalCore& core, std::size_t i, double pending_heat_J = 0.0);
  /// Books particle i just appended (inlets): its enthalpy and water join the particles' holdings.
  void record_insertion(const ThermalCore& core, std::size_t i);
  /// `walls_gave_J`: the heat all walls gave since the start (DemSystem::wall_heat_out_J summed),
  /// given when the particles have contact heat; it adds the wall heat book.
  [[nodiscard]] LedgerClosure close(const ThermalCore& core, std::optional<double> walls_gave_J = {}) const;

  [[nodiscard]] double heat_from_gas_J() const noexcept { return heat_from_gas_J_.value(); }
  [[nodiscard]] double external_heat_J() const noexcept { return external_heat_J_.value(); }
  [[nodiscard]] double vapour_enthalpy_J() const noexcept { return vapour_enthalpy_J_.value(); }
  [[nodiscard]] double vapour_released_kg() const noexcept { return vapour_released_kg_.value(); }
  /// Every total (each as its sum and compensation), for restart files (restore takes what saved gave).
  [[nodiscard]] std::vector<double> saved() const;
  void restore(std::span<const double> totals);

 private:
  template <class Ledger>
  static auto totals(Ledger& ledger);  // every total, in the order of saved()
  // Holdings: at the start and of inserted particles (signed and |H_i|), and what left.
  CompensatedSum initial_enthalpy_J_, initial_enthalpy_magnitude_J_, initial_water_kg_;
  CompensatedSum removed_enthalpy_J_, removed_enthalpy_magnitude_J_, removed_water_kg_;
  // Flows: net, and gross (sum of |per particle and window|).
  CompensatedSum heat_from_gas_J_, external_heat_J_, vapour_enthalpy_J_, vapour_released_kg_;
  CompensatedSum heat_from_gas_gross_J_, external_heat_gross_J_, vapour_enthalpy_gross_J_, vapour_released_gross_kg_;
  CompensatedSum contact_heat_gross_J_;
};

}  // namespace kiln::particles
