#include "runs/coupled_books.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <fmt/format.h>

#include "runs/drying_summary.hpp"

namespace kiln::particles {

namespace {

// What the particles exchanged against what the cells received, per quantity (the cells' side
// rebuilt from the values sent).
std::vector<Book> exchange_books(const coupling::ParticleTotals& p, const coupling::SentTotals& s) {
  const double m = p.drag_impulse_scale;
  auto book = [](const char* name, const char* unit, double particles, double cells, double scale) {
    Book b{name, unit, "particles exchanged", particles, {{"cells received", cells}}};
    b.scale = std::max({std::abs(particles), std::abs(cells), scale});
    return b;
  };
  return {book("solid volume x time between particles and cells", "m3 s", p.volume_time, s.volume_time, 0.0),
          book("heat into the gas between particles and cells", "J", -p.heat_from_gas_J, s.heat_J, p.heat_scale_J),
          book("vapour between particles and cells", "kg", p.vapour_kg, s.vapour_kg, p.vapour_scale_kg),
          book("vapour enthalpy between particles and cells", "J", p.vapour_enthalpy_J, s.vapour_enthalpy_J,
               p.vapour_enthalpy_scale_J),
          book("drag momentum x between particles and cells", "N s", -p.drag_impulse.x, s.momentum_to_gas.x, m),
          book("drag momentum y between particles and cells", "N s", -p.drag_impulse.y, s.momentum_to_gas.y, m),
          book("drag momentum z between particles and cells", "N s", -p.drag_impulse.z, s.momentum_to_gas.z, m)};
}

// The members of the totals in one list, for saving and restoring them (pointers to const for
// const totals).
template <class T>
  requires std::same_as<std::remove_const_t<T>, coupling::ParticleTotals>
auto members(T& a) {
  return std::array{&a.volume_time,  &a.drag_impulse.x, &a.drag_impulse.y,   &a.drag_impulse.z,
                    &a.drag_impulse_scale, &a.heat_from_gas_J, &a.vapour_kg, &a.vapour_enthalpy_J,
                    &a.heat_scale_J, &a.vapour_scale_kg, &a.vapour_enthalpy_scale_J};
}
template <class T>
  requires std::same_as<std::remove_const_t<T>, coupling::SentTotals>
auto members(T& s) {
  return std::array{&s.volume_time, &s.momentum_to_gas.x, &s.momentum_to_gas.y, &s.momentum_to_gas.z,
                    &s.heat_J,      &s.vapour_kg,         &s.vapour_enthalpy_J};
}
template <class T>
std::vector<double> values(const T& totals) {
  std::vector<double> v;
  for (const double* m : members(totals)) v.push_back(*m);
  return v;
}
template <class T>
void set_values(T& totals, const std::vector<double>& v) {
  const auto m = members(totals);
  for (std::size_t k = 0; k < m.size() && k < v.size(); ++k) *m[k] = v[k];
}

// Adds one window's totals to the running ones, member by member in compensated sums (thousands
// of windows add up as exactly as one), and leaves their values in `totals`.
template <class T>
void accumulate(T& totals, std::vector<CompensatedSum>& sums, const T& window) {
  const auto dst = members(totals);
  const auto src = members(window);
  sums.resize(dst.size());
  for (std::size_t k = 0; k < dst.size(); ++k) {
    sums[k] += *src[k];
    *dst[k] = sums[k].value();
  }
}

// A running total in a restart file: the sums' value parts under `name`, their compensations
// under `name:compensation`.
void save_sums(restart::Arrays& a, const std::string& name, const std::vector<CompensatedSum>& sums) {
  auto& parts = a[name];
  auto& compensations = a[name + ":compensation"];
  for (const auto& s : sums) {
    parts.push_back(s.value_part());
    compensations.push_back(s.compensation());
  }
}
template <class T>
void restore_sums(const restart::Arrays& a, const std::string& name, T& totals, std::vector<CompensatedSum>& sums) {
  const std::size_t n = members(totals).size();
  const auto& parts = restart::take(a, name, n);
  const auto& compensations = restart::take(a, name + ":compensation", n);
  sums.clear();
  for (std::size_t k = 0; k < n; ++k) sums.emplace_back(parts[k], compensations[k]);
  T zero{};
  accumulate(totals, sums, zero);
}

}  // namespace

std::vector<double> to_values(const coupling::ParticleTotals& t) { return values(t); }
std::vector<double> to_values(const coupling::SentTotals& t) { return values(t); }
void from_values(const std::vector<double>& v, coupling::ParticleTotals& t) { set_values(t, v); }
void from_values(const std::vector<double>& v, coupling::SentTotals& t) { set_values(t, v); }

CoupledBooks::CoupledBooks(const std::filesystem::path& dir, const ThermalCore* core, std::vector<Zone> zones,
                           bool append)
    : zones_(std::move(zones)), zone_vapour_kg_(zones_.size(), 0.0) {
  if (core) thermal_.emplace(*core);
  ledger_ = std::make_unique<CsvWriter>(
      dir / "ledger.csv",
      std::vector<std::string>{"time_s", "particles", "particle_enthalpy_J", "particle_water_kg",
                               "particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J",
                               "vapour_enthalpy_J", "energy_residual_J", "water_lost_kg", "vapour_released_kg",
                               "water_residual_kg", "heat_to_gas_sent_J", "vapour_sent_kg", "vapour_enthalpy_sent_J",
                               "solid_volume_time_sent_m3s", "drag_impulse_x_Ns", "drag_impulse_y_Ns",
                               "drag_impulse_z_Ns", "momentum_sent_x_Ns", "momentum_sent_y_Ns", "momentum_sent_z_Ns",
                               "wall_heat_out_J", "outlet_particles", "outlet_mass_kg", "outlet_water_kg",
                               "outlet_enthalpy_J", "energy_book_scale_J", "water_book_scale_kg"},
      17, append);
  if (!zones_.empty()) {
    zones_csv_ = std::make_unique<TextFile>(dir / "zones.csv", append);
    if (zones_csv_->size() == 0)
      zones_csv_->append("time_s,zone,particles,T_mean_K,T_std_K,moisture_wb_mean,moisture_wb_std,drying_rate_kg_per_s\n");
  }
}

restart::Arrays CoupledBooks::saved() const {
  restart::Arrays a{{"zone_vapour_kg", zone_vapour_kg_}};
  save_sums(a, "exchanged", exchanged_sums_);
  save_sums(a, "delivered", delivered_sums_);
  save_sums(a, "sent", sent_sums_);
  if (thermal_) a["thermal_ledger"] = thermal_->saved();
  return a;
}

void CoupledBooks::restore(const restart::Arrays& a) {
  restore_sums(a, "exchanged", exchanged_, exchanged_sums_);
  restore_sums(a, "delivered", delivered_, delivered_sums_);
  restore_sums(a, "sent", sent_, sent_sums_);
  zone_vapour_kg_ = restart::take(a, "zone_vapour_kg", zones_.size());
  if (thermal_) thermal_->restore(restart::take(a, "thermal_ledger", thermal_->saved().size()));
}

void CoupledBooks::add_window(const coupling::ParticleTotals& e, const ThermalCore* core, double contact_heat_gross_J) {
  accumulate(exchanged_, exchanged_sums_, e);
  if (thermal_ && core) thermal_->add_window(*core, contact_heat_gross_J);
}

void CoupledBooks::add_sent(const coupling::SentTotals& s, const coupling::ParticleTotals& e) {
  accumulate(delivered_, delivered_sums_, e);
  accumulate(sent_, sent_sums_, s);
}

void CoupledBooks::add_zone_vapour(const std::vector<Vec3>& x, const ThermalCore& core) {
  const auto& released = core.exchange().vapour_released_kg;
  for (std::size_t i = 0; i < released.size() && i < x.size(); ++i)
    for (std::size_t z = 0; z < zones_.size(); ++z)
      if (zones_[z].contains(x[i])) zone_vapour_kg_[z] += released[i];
}

void CoupledBooks::write_ledger_row(double t, const ThermalCore* core, double wall_heat, const OutletTotals& o) {
  LedgerClosure c;
  double q_gas = 0, q_ext = 0, h_vap = 0;
  if (thermal_ && core) {
    c = thermal_->close(*core);
    q_gas = thermal_->heat_from_gas_J();
    q_ext = thermal_->external_heat_J();
    h_vap = thermal_->vapour_enthalpy_J();
  }
  const auto& p = exchanged_;
  const std::vector<double> row{t,
                                core ? static_cast<double>(core->size()) : 0.0,
                                c.held_enthalpy_J,
                                c.held_water_kg,
                                c.energy_change_J,
                                q_gas,
                                q_ext,
                                h_vap,
                                c.energy_change_J - c.energy_exchanged_J,
                                c.water_change_kg,
                                c.water_evaporated_kg,
                                c.water_change_kg - c.water_evaporated_kg,
                                sent_.heat_J,
                                sent_.vapour_kg,
                                sent_.vapour_enthalpy_J,
                                sent_.volume_time,
                                p.drag_impulse.x,
                                p.drag_impulse.y,
                                p.drag_impulse.z,
                                sent_.momentum_to_gas.x,
                                sent_.momentum_to_gas.y,
                                sent_.momentum_to_gas.z,
                                wall_heat,
                                o.count,
                                o.mass_kg,
                                o.water_kg,
                                o.enthalpy_J,
                                c.books.empty() ? 0.0 : c.books[0].scale,
                                c.books.empty() ? 0.0 : c.books[1].scale};
  ledger_->write_row(row);
}

void CoupledBooks::write_zones(double t, const std::vector<Vec3>& x, const ThermalCore& core, double interval) {
  if (!zones_csv_) return;
  std::vector<double> wb(core.size());
  for (std::size_t i = 0; i < core.size(); ++i) wb[i] = wet_basis(core, i);
  std::vector<std::size_t> members;
  std::string rows;
  for (std::size_t z = 0; z < zones_.size(); ++z) {
    members.clear();
    for (std::size_t i = 0; i < x.size() && i < core.size(); ++i)
      if (zones_[z].contains(x[i]) && !core.evaporated(i)) members.push_back(i);
    const auto T = mean_std(core.temperature_K(), members);
    const auto X = mean_std(wb, members);
    rows += fmt::format("{:.9g},{},{},{:.9g},{:.6g},{:.9g},{:.6g},{:.9g}\n", t, zones_[z].name, members.size(), T.mean,
                        T.std, X.mean, X.std, interval > 0 ? zone_vapour_kg_[z] / interval : 0.0);
    zone_vapour_kg_[z] = 0;
  }
  zones_csv_->append(rows);  // all zones of this time, or none
}

std::vector<Book> CoupledBooks::books(const ThermalCore* core, std::optional<double> walls_gave_J) const {
  std::vector<Book> out;
  if (thermal_ && core) out = thermal_->close(*core, walls_gave_J).books;
  for (auto& b : exchange_books(delivered_, sent_)) out.push_back(std::move(b));
  return out;
}

std::string CoupledBooks::verdict(const ThermalCore* core, double tolerance, std::optional<double> walls_gave_J) const {
  return leaks(books(core, walls_gave_J), tolerance);
}

std::string CoupledBooks::closure_summary(const ThermalCore* core, std::optional<double> walls_gave_J) const {
  double worst = 0;
  for (const auto& b : exchange_books(delivered_, sent_)) worst = std::max(worst, b.relative_residual());
  std::string out = fmt::format("particles -> cells close to {:.2e} relative", worst);
  if (thermal_ && core) {
    const auto c = thermal_->close(*core, walls_gave_J);
    out += fmt::format("; particle energy to {:.2e}, water to {:.2e}", c.energy_relative_residual(),
                       c.water_relative_residual());
    if (walls_gave_J) out += fmt::format(", wall heat to {:.2e}", c.books.back().relative_residual());
  }
  return out;
}

}  // namespace kiln::particles
