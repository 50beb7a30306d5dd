// Everything the solver carries from one step to the next, by name, for the restart files of a
// coupled run (coupling/fluid_restart.hpp): restore(restart_state()) of the same scene continues bit
// for bit. A new field or work array the step keeps (a turbulence model's k and epsilon) is one more
// row of restart_arrays().
#include <fmt/format.h>

#include "equations/face_kinds.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

namespace {

// The record's numbers in one list (pointers to const for a const record).
template <class Record>
auto members(Record& r) {
  std::vector<decltype(&r.time_s)> m{&r.time_s, &r.dt_s, &r.courant, &r.continuity_error};
  for (auto* q : {&r.mass, &r.energy, &r.vapour}) m.insert(m.end(), {&q->in, &q->out, &q->wall, &q->source, &q->stored});
  return m;
}

std::vector<double> record_values(const StepRecord& r) {
  std::vector<double> v;
  for (const double* m : members(r)) v.push_back(*m);
  v.insert(v.end(), {static_cast<double>(r.momentum_iterations), static_cast<double>(r.pressure_iterations),
                     static_cast<double>(r.scalar_substeps)});
  return v;
}

void set_record(StepRecord& r, const std::vector<double>& v) {
  const auto m = members(r);
  for (std::size_t k = 0; k < m.size(); ++k) *m[k] = v[k];
  r.momentum_iterations = static_cast<int>(v[m.size()]);
  r.pressure_iterations = static_cast<int>(v[m.size() + 1]);
  r.scalar_substeps = static_cast<int>(v[m.size() + 2]);
}

}  // namespace

// Every double array carried between steps, with its name in the restart file; Self is FluidSolver
// or const FluidSolver (then the arrays are const).
template <class Self>
auto FluidSolver::restart_arrays(Self& self) {
  auto& s = self.state_;
  std::vector<std::pair<std::string, decltype(&s.p)>> a{
      {"p", &s.p}, {"T", &s.T}, {"Y", &s.Y}, {"eps", &s.eps}, {"eps_old", &s.eps_old}, {"rho", &s.rho}, {"mu", &s.mu},
      {"mu_eff", &s.mu_eff}, {"conductivity", &s.conductivity}, {"diffusivity", &s.diffusivity}, {"beta", &s.beta},
      {"heat_source", &s.heat_source}, {"vapour_source", &s.vapour_source},
      {"vapour_enthalpy_source", &s.vapour_enthalpy_source}, {"eps_window_start", &self.eps_window_start_},
      {"eps_window_end", &self.eps_window_end_}, {"gamma", &self.gamma_}, {"scalar_source", &self.scalar_source_},
      {"mass_source", &self.mass_source_},
      {"heat_capacity", &self.heat_capacity_}};
  if (self.turbulence_)
    for (const auto& [name, v] : self.turbulence_->fields()) a.emplace_back(name, v);
  for (int d = 0; d < 3; ++d) {
    const auto i = static_cast<std::size_t>(d);
    a.emplace_back(fmt::format("u{}", d), &s.u[i]);
    a.emplace_back(fmt::format("flux{}", d), &s.flux[i]);
    a.emplace_back(fmt::format("drag_explicit{}", d), &s.drag_explicit[i]);
    a.emplace_back(fmt::format("u_old{}", d), &self.u_old_[i]);
  }
  return a;
}

restart::Arrays FluidSolver::restart_state() const {
  restart::Arrays out;
  for (const auto& [name, v] : restart_arrays(*this)) out[name] = *v;
  for (int d = 0; d < 3; ++d) {
    const auto& f = state_.face[static_cast<std::size_t>(d)];
    auto& kinds = out[fmt::format("face{}", d)];
    for (const FaceKind k : f) kinds.push_back(static_cast<double>(k));
  }
  out["last_step"] = record_values(last_);
  out["totals"] = record_values(totals_);
  out["initial"] = record_values(initial_);
  out["scalars"] = {time_, last_dt_, settings_.vapour ? 1.0 : 0.0, mass_source_on_ ? 1.0 : 0.0};
  if (gas_->density_form() == DensityForm::ideal_gas) out["thermodynamic_pressure"] = {thermodynamic_pressure_};
  return out;
}

void FluidSolver::restore(const restart::Arrays& saved) {
  const auto& scalars = restart::take(saved, "scalars", 4);
  time_ = scalars[0];
  last_dt_ = scalars[1];
  settings_.vapour = scalars[2] != 0.0;
  mass_source_on_ = scalars[3] != 0.0;
  if (gas_->density_form() == DensityForm::ideal_gas)
    thermodynamic_pressure_ = restart::take(saved, "thermodynamic_pressure", 1)[0];
  const std::size_t size = grid_.layout().size;
  for (const auto& [name, v] : restart_arrays(*this)) {  // empty: an array the run does not use (no vapour)
    const auto it = saved.find(name);
    *v = restart::take(saved, name, it != saved.end() && it->second.empty() ? 0 : size);
  }
  for (int d = 0; d < 3; ++d) {
    auto& f = state_.face[static_cast<std::size_t>(d)];
    const auto& kinds = restart::take(saved, fmt::format("face{}", d), size);
    for (std::size_t k = 0; k < size; ++k) f[k] = static_cast<FaceKind>(static_cast<int>(kinds[k]));
  }
  const std::size_t record = record_values(last_).size();
  set_record(last_, restart::take(saved, "last_step", record));
  set_record(totals_, restart::take(saved, "totals", record));
  set_record(initial_, restart::take(saved, "initial", record));
  bc_.apply_schedules(time_);  // the inlet velocities of the last step, which the next time step is chosen with
}

}  // namespace kiln::fluid
