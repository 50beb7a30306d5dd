#include "coupling/window_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <stdexcept>

#include "kiln/units/constants.hpp"

namespace kiln::particles::coupling {

namespace {

double sphere_volume(double d) { return constants::pi / 6.0 * d * d * d; }

void zero(std::vector<double>& v, std::size_t n) { v.assign(n, 0.0); }

}  // namespace

std::vector<double> solid_fraction(const CellLocator& cells, std::span<const Vec3> x, std::span<const double> d) {
  WeightTable w;
  cells.weights(x, w);
  std::vector<double> phi(cells.cells(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) w.deposit(i, sphere_volume(d[i]), phi);
  for (std::size_t c = 0; c < phi.size(); ++c) phi[c] /= cells.volume(c);
  return phi;
}

WindowCoupling::WindowCoupling(const CellLocator& cells, DragOptions drag, std::size_t thermal_samples)
    : cells_(cells), drag_(drag), thermal_samples_(thermal_samples) {}

void WindowCoupling::begin_window(const GasOnCells& gas, std::span<const Vec3> x, std::span<const double> d,
                                  long substeps) {
  const std::size_t nc = cells_.cells(), n = x.size();
  if (drag_.law &&
      (gas.gas_density().size() != nc || gas.gas_viscosity().size() != nc || gas.gas_velocity().size() != 3 * nc))
    throw std::invalid_argument("window coupling: drag needs gas_velocity, gas_density and gas_viscosity on every cell");
  gas_ = gas;
  substeps_ = std::max(1L, substeps);
  substep_ = 0;
  // Solid fraction at the window start, for the porosity the drag law and the thermal core see.
  start_solid_ = solid_fraction(cells_, x, d);
  porosity_cells_.resize(nc);
  for (std::size_t c = 0; c < nc; ++c) porosity_cells_[c] = std::clamp(1.0 - start_solid_[c], drag_.min_porosity, 1.0);
  zero(sums_.volume_time, nc);
  zero(sums_.beta_time, drag_.law ? nc : 0);
  zero(sums_.beta_u_time, drag_.law ? 3 * nc : 0);
  zero(sums_.heat_J, nc);
  // The vapour sums are sized by add_exchange, only when the particles exchange vapour (drying).
  sums_.vapour_kg.clear();
  sums_.vapour_enthalpy_J.clear();
  totals_ = {};
  slip_sum_.assign(n, 0.0);
  slip_steps_.assign(n, 0);
  thermal_w_.resize(n);
  for (auto& t : thermal_w_) t.clear();
  thermal_n_.assign(n, 0);
}

void WindowCoupling::append(std::size_t count) {
  slip_sum_.resize(slip_sum_.size() + count, 0.0);
  slip_steps_.resize(slip_steps_.size() + count, 0);
  thermal_w_.resize(thermal_w_.size() + count);
  thermal_n_.resize(thermal_n_.size() + count, 0);
}

void WindowCoupling::swap_remove(std::size_t i) {
  auto move_last = [i](auto& v) {
    v[i] = std::move(v.back());
    v.pop_back();
  };
  move_last(slip_sum_);
  move_last(slip_steps_);
  move_last(thermal_w_);
  move_last(thermal_n_);
}

void WindowCoupling::sample_thermal(std::size_t i) {
  auto& acc = thermal_w_[i];
  for (std::size_t k = i * w_.stride; k < (i + 1) * w_.stride; ++k) {
    if (w_.weight[k] == 0.0) continue;
    const auto it = std::ranges::find(acc, w_.cell[k], &Weighted::cell);
    if (it == acc.end()) acc.push_back({w_.cell[k], w_.weight[k]});
    else it->weight += w_.weight[k];
  }
  ++thermal_n_[i];
}

void WindowCoupling::substep(std::span<const Vec3> x, std::span<const Vec3> v, std::span<const double> d, double dt,
                             std::span<Vec3> force) {
  const std::size_t n = x.size();
  if (slip_sum_.size() != n) throw std::logic_error("window coupling: particle count changed without append/swap_remove");
  cells_.weights(x, w_);
  gas_at_particles(v, d);
  ++substep_;
  if (drag_.law) drag_coefficients();
  const bool grad_p = drag_.law && drag_.pressure_gradient_force && !gas_.gas_pressure_gradient().empty();
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (count > parallel_min_particles)
  for (std::ptrdiff_t p = 0; p < count; ++p) {
    const auto i = static_cast<std::size_t>(p);
    force[i] = drag_.law ? beta_[i] * slip_[i] : Vec3{};
    if (!grad_p) continue;
    const double vp = sphere_volume(d[i]);
    force[i] += Vec3{pressure_gradient_force(vp, w_.interpolate(i, gas_.gas_pressure_gradient(), 3, 0)),
                     pressure_gradient_force(vp, w_.interpolate(i, gas_.gas_pressure_gradient(), 3, 1)),
                     pressure_gradient_force(vp, w_.interpolate(i, gas_.gas_pressure_gradient(), 3, 2))};
  }
  add_to_sums(v, d, dt);
}

// Per particle, in parallel: the thermal weight samples, the slip against the gas velocity at the
// particle (zero when the fluid sends none) and what the drag law needs.
void WindowCoupling::gas_at_particles(std::span<const Vec3> v, std::span<const double> d) {
  const auto n = static_cast<std::ptrdiff_t>(v.size());
  const auto K = static_cast<long>(thermal_samples_);
  const bool sample_all = K > 0 && ((substep_ + 1) * K / substeps_ > substep_ * K / substeps_ || substep_ + 1 >= substeps_);
  slip_.resize(v.size());
  if (drag_.law) drag_in_.resize(v.size());
  const auto u = gas_.gas_velocity(), density = gas_.gas_density(), viscosity = gas_.gas_viscosity();
  const bool has_velocity = !u.empty();
#pragma omp parallel for schedule(static) if (n > parallel_min_particles)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto i = static_cast<std::size_t>(p);
    if (K > 0 && (sample_all || thermal_n_[i] == 0)) sample_thermal(i);
    // One pass over the particle's cells for every field (each summed in slot order, as
    // WeightTable::interpolate does).
    Vec3 ug;
    double rho = 0, mu = 0, eps = 0;
    for (std::size_t k = i * w_.stride; k < (i + 1) * w_.stride; ++k) {
      const std::size_t c = w_.cell[k];
      const double w = w_.weight[k];
      if (has_velocity) ug += Vec3{w * u[3 * c], w * u[3 * c + 1], w * u[3 * c + 2]};
      if (!drag_.law) continue;
      rho += w * density[c];
      mu += w * viscosity[c];
      eps += w * porosity_cells_[c];
    }
    slip_[i] = ug - v[i];
    const double speed = norm(slip_[i]);
    slip_sum_[i] += speed;
    ++slip_steps_[i];
    if (drag_.law) drag_in_[i] = {d[i], speed, rho, mu, eps};
  }
}

// beta of every particle, one batch per thread.
void WindowCoupling::drag_coefficients() {
  const std::size_t n = drag_in_.size();
  beta_.resize(n);
#pragma omp parallel if (static_cast<std::ptrdiff_t>(n) > parallel_min_particles)
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
    drag_.law->coefficients(std::span<const DragSample>(drag_in_).subspan(lo, hi - lo),
                            std::span<double>(beta_).subspan(lo, hi - lo));
  }
}

// The sub-step's volume x time and drag integrals on the cells and in the totals. Particles share
// cells, so each thread adds to the cells it owns (blocks of `cell_block` consecutive cells dealt out
// in turn) while reading every particle in order: each cell still receives its terms in particle
// order, and the sums are the same bit for bit with any number of threads.
void WindowCoupling::add_to_sums(std::span<const Vec3> v, std::span<const double> d, double dt) {
  const auto n = static_cast<std::ptrdiff_t>(v.size());
#pragma omp parallel if (n > parallel_min_particles)
  {
    const auto owner = static_cast<std::size_t>(omp_get_thread_num());
    if (owner == 0) add_to_totals(v, d, dt);
    add_to_cells(v, d, dt, owner, static_cast<std::size_t>(omp_get_num_threads()));
  }
}

void WindowCoupling::add_to_totals(std::span<const Vec3> v, std::span<const double> d, double dt) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    totals_.volume_time += sphere_volume(d[i]) * dt;
    if (!drag_.law) continue;
    const Vec3 f = beta_[i] * slip_[i];
    totals_.drag_impulse += f * dt;
    totals_.drag_impulse_scale += (std::abs(f.x) + std::abs(f.y) + std::abs(f.z)) * dt;
  }
}

// The cell sums of the cells (c / cell_block) % owners == owner, one pass over each particle's
// cells for all five sums (each added in slot order).
void WindowCoupling::add_to_cells(std::span<const Vec3> v, std::span<const double> d, double dt, std::size_t owner,
                                  std::size_t owners) {
  constexpr std::size_t cell_block = 16;  // 128 bytes of a sum: threads seldom write the same cache line
  const bool drag = drag_.law != nullptr;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double volume_time = sphere_volume(d[i]) * dt;
    const double b = drag ? beta_[i] : 0.0;
    const double beta_time = b * dt, bux = b * v[i].x * dt, buy = b * v[i].y * dt, buz = b * v[i].z * dt;
    for (std::size_t k = i * w_.stride; k < (i + 1) * w_.stride; ++k) {
      const std::size_t c = w_.cell[k];
      if (owners > 1 && (c / cell_block) % owners != owner) continue;
      const double w = w_.weight[k];
      sums_.volume_time[c] += w * volume_time;
      if (!drag) continue;
      sums_.beta_time[c] += w * beta_time;
      sums_.beta_u_time[3 * c] += w * bux;
      sums_.beta_u_time[3 * c + 1] += w * buy;
      sums_.beta_u_time[3 * c + 2] += w * buz;
    }
  }
}

double WindowCoupling::interpolate_mean(std::size_t i, std::span<const double> field, double fallback) const {
  if (field.empty()) return fallback;
  double v = 0;
  for (const auto& e : thermal_w_[i]) v += e.weight * field[e.cell];
  return v / thermal_n_[i];
}

void WindowCoupling::gas_samples(std::span<GasSample> out) const {
  if (thermal_samples_ == 0) throw std::logic_error("window coupling: gas_samples without thermal samples");
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (thermal_n_[i] == 0) throw std::logic_error("window coupling: gas_samples before any sub-step");
    GasSample& g = out[i];
    g.temperature_K = interpolate_mean(i, gas_.gas_temperature(), g.temperature_K);
    g.pressure_Pa = interpolate_mean(i, gas_.gas_pressure(), constants::standard_pressure);
    g.vapour_mass_fraction = std::clamp(interpolate_mean(i, gas_.vapour_mass_fraction(), 0.0), 0.0, 1.0);
    g.slip_speed_m_per_s = slip_steps_[i] > 0 ? slip_sum_[i] / static_cast<double>(slip_steps_[i]) : 0.0;
    g.porosity = std::clamp(interpolate_mean(i, porosity_cells_, 1.0), 1e-6, 1.0);
  }
}

void WindowCoupling::add_exchange(const WindowExchange& e) {
  if (thermal_samples_ == 0) throw std::logic_error("window coupling: add_exchange without thermal samples");
  auto spread = [&](std::span<const double> per_particle, double sign, std::vector<double>& cells, double& total,
                    double& scale) {
    for (std::size_t i = 0; i < per_particle.size(); ++i) {
      total += per_particle[i];
      scale += std::abs(per_particle[i]);
      const double q = sign * per_particle[i] / thermal_n_[i];
      for (const auto& w : thermal_w_[i]) cells[w.cell] += w.weight * q;
    }
  };
  spread(e.heat_from_gas_J, -1.0, sums_.heat_J, totals_.heat_from_gas_J, totals_.heat_scale_J);
  if (e.vapour_released_kg.empty()) return;  // no drying model: no vapour to spread
  if (sums_.vapour_kg.empty()) {
    zero(sums_.vapour_kg, cells_.cells());
    zero(sums_.vapour_enthalpy_J, cells_.cells());
  }
  spread(e.vapour_released_kg, 1.0, sums_.vapour_kg, totals_.vapour_kg, totals_.vapour_scale_kg);
  spread(e.vapour_enthalpy_J, 1.0, sums_.vapour_enthalpy_J, totals_.vapour_enthalpy_J, totals_.vapour_enthalpy_scale_J);
}

}  // namespace kiln::particles::coupling
