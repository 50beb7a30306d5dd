// The gas's books (solver/balance.hpp): what a step brought in and took out through the boundaries,
// what the sources added, what the gas stores at its end, and the totals since t = 0. A new equation
// with a conserved quantity adds its column to StepRecord and its lines here.
#include "kiln/properties/water.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

double latent_heat_at_reference() {
  static const double L = water::latent_heat(T_ref);
  return L;
}

StepRecord FluidSolver::storage() const {
  StepRecord r;
  const double V = grid_.cell_volume();
  const double cp = gas_->heat_capacity();
  double m = 0.0, e = 0.0, v = 0.0;
  const bool latent = settings_.energy && settings_.vapour;  // the energy books hold the vapour's latent heat
  const double L = latent_heat_at_reference();
  for_each_cell(grid_.layout(), [&](int, int, int, std::ptrdiff_t pp) {
    if (grid_.is_solid(pp)) return;
    const auto p = static_cast<std::size_t>(pp);
    const double mass = state_.rho[p] * state_.eps[p] * V;
    m += mass;
    e += mass * ((heat_capacity_.empty() ? cp : heat_capacity_[p]) * (state_.T[p] - T_ref) + (latent ? L * state_.Y[p] : 0.0));
    v += mass * state_.Y[p];
  });
  r.mass.stored = m;
  r.energy.stored = e;
  r.vapour.stored = v;
  r.time_s = time_;
  return r;
}

// The energy books count the mixture enthalpy c_p (T - T_ref) + Y L(T_ref) (latent_heat_at_reference),
// so that they add up to what the particles sent: the vapour's fluxes and source, times L(T_ref),
// join the sensible ones. Without the vapour equation the evaporated vapour is not kept: its latent
// heat is booked as a source that leaves the gas at once (energy out).
void FluidSolver::add_latent_heat_to_energy_books(StepRecord& r, double dt) const {
  const double L = latent_heat_at_reference();
  if (settings_.vapour) {
    r.energy.in += L * r.vapour.in;
    r.energy.out += L * r.vapour.out;
    r.energy.wall += L * r.vapour.wall;
    r.energy.source += L * r.vapour.source;
    return;
  }
  if (state_.vapour_source.empty()) return;
  const double V = grid_.cell_volume();
  double vapour_kg = 0.0;
  for_each_cell(grid_.layout(), [&](int, int, int, std::ptrdiff_t p) {
    if (!grid_.is_solid(p)) vapour_kg += state_.vapour_source[static_cast<std::size_t>(p)] * V * dt;
  });
  r.energy.source += L * vapour_kg;
  r.energy.out += L * vapour_kg;
}

// Mass through the non-periodic boundary faces over the step (flux > 0 into the domain), and the
// vapour's mass source when it enters continuity.
void FluidSolver::book_mass_flows(double dt, StepRecord& r) const {
  const auto& l = grid_.layout();
  const double V = grid_.cell_volume();
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic(d)) continue;
    for_each_boundary_face(l, d, [&](int side, const std::array<int, 3>&, std::size_t f) {
      const double F = state_.flux[d][f] * (side == 0 ? 1.0 : -1.0);  // into the domain
      if (F > 0.0) r.mass.in += F * dt;
      else r.mass.out -= F * dt;
    });
  }
  if (mass_source_on_)
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) {
      if (!grid_.is_solid(p)) r.mass.source += mass_source_[static_cast<std::size_t>(p)] * V * dt;
    });
}

// At the end of the step (time_ already advanced): what the gas stores now.
void FluidSolver::book_storage(StepRecord& r) const {
  const StepRecord stored = storage();
  r.time_s = time_;
  r.mass.stored = stored.mass.stored;
  r.energy.stored = stored.energy.stored;
  r.vapour.stored = stored.vapour.stored;
}

void FluidSolver::add_to_totals(const StepRecord& r) {
  for (auto [tot, add] : {std::pair{&totals_.mass, &r.mass}, std::pair{&totals_.energy, &r.energy},
                          std::pair{&totals_.vapour, &r.vapour}}) {
    tot->in += add->in;
    tot->out += add->out;
    tot->wall += add->wall;
    tot->source += add->source;
    tot->stored = add->stored;
  }
  totals_.time_s = time_;
  totals_.dt_s += r.dt_s;
  totals_.courant = std::max(totals_.courant, r.courant);
}

void append_books(std::vector<double>& row, const StepRecord& r, const StepRecord& before) {
  for (auto [q, b] : {std::pair{&r.mass, &before.mass}, std::pair{&r.energy, &before.energy},
                      std::pair{&r.vapour, &before.vapour}}) {
    row.push_back(q->in);
    row.push_back(q->out);
    if (q == &r.energy) row.push_back(q->wall);
    row.push_back(q->source);
    row.push_back(q->stored);
    row.push_back(q->imbalance(b->stored));
  }
}

}  // namespace kiln::fluid
