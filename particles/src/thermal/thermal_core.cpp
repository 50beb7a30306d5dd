#include "thermal/thermal_core.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <stdexcept>

#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"
#include "thermal/range_warnings.hpp"
#include "thermal/thermal_batch.hpp"
#include "thermal/window_constants.hpp"

namespace kiln::particles {

namespace {

using C = ParticleConstants;
constexpr double T_ref = constants::enthalpy_reference_temperature;

// The constants a particle keeps: the moisture ones only with a drying model.
std::vector<NamedColumn<C>> constant_columns(const StateLayout& layout) {
  std::vector<NamedColumn<C>> c{{"dry_mass_kg", &C::dry_mass_kg}, {"diameter_m", &C::diameter_m}};
  if (layout.drying)
    c.insert(c.end(), {{"critical_moisture_kg", &C::critical_moisture_kg}, {"moisture_scale_kg", &C::moisture_scale_kg}});
  return c;
}

template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

}  // namespace

struct ThermalCore::Impl {
  ThermalModels models;
  StateLayout layout;
  ParticleConstants constants;
  WindowConstants window;
  std::vector<double> state;  // particles x layout.states()
  std::vector<std::uint8_t> dry;  // per particle: dried out (see DryingPoint::dry); drying only
  std::vector<std::unique_ptr<BatchIntegrator>> integrators;
  std::vector<char> batch_changed;
  WindowExchange exchange;
  std::vector<double> temperature, moisture;
  IntegrationStats retired_stats;  // of integrators that were dropped
  RangeWarnings warnings{models.material};

  explicit Impl(const SceneFile& scene) : models(ThermalModels::from_scene(scene)), layout{models.drying != nullptr} {}
  [[nodiscard]] ParticleView view() const {
    return {temperature, moisture, constants.diameter_m, constants.dry_mass_kg, window.gas_temperature_K,
            [this](std::size_t i) { return evaporated(i); }};
  }

  [[nodiscard]] std::size_t size() const { return constants.dry_mass_kg.size(); }
  [[nodiscard]] std::size_t states() const { return layout.states(); }
  [[nodiscard]] double* block(std::size_t i) { return state.data() + i * states(); }
  [[nodiscard]] const double* block(std::size_t i) const { return state.data() + i * states(); }
  [[nodiscard]] double moisture_of(std::size_t i) const {
    return layout.drying ? block(i)[StateLayout::moisture] : 0.0;
  }
  [[nodiscard]] double temperature_of(std::size_t i) const {
    return temperature_from_enthalpy(block(i)[0], constants.dry_mass_kg[i], moisture_of(i),
                                     models.material.solid_heat_capacity_J_per_kgK);
  }
  void mark_changed(std::size_t particle) {
    const std::size_t b = particle / models.batch_size;
    if (b < batch_changed.size()) batch_changed[b] = 1;
  }
  [[nodiscard]] bool evaporated(std::size_t i) const {
    return layout.drying && models.material.is_droplet() && dry[i] && moisture_of(i) <= 0.0;
  }
  void refresh_view(std::size_t i) {
    // An evaporated droplet has no heat capacity, so no temperature of its own: its vapour went
    // into the gas, whose temperature it shows (T_ref before it has seen any gas).
    const bool gone = evaporated(i);
    const bool gas_known = i < window.gas_temperature_K.size();
    temperature[i] = gone ? (gas_known ? window.gas_temperature_K[i] : T_ref) : temperature_of(i);
    if (layout.drying) moisture[i] = moisture_of(i);
    if (models.material.is_droplet()) constants.diameter_m[i] = droplet_diameter(moisture_of(i));
  }
  void refresh_views() {
    const std::size_t n = size();
    temperature.resize(n);
    if (layout.drying) moisture.resize(n);
    for (std::size_t i = 0; i < n; ++i) refresh_view(i);
  }
  void append_moisture_constants(double water_kg, double dry_mass) {
    const double critical = models.material.critical_moisture_dry_basis * dry_mass;
    constants.critical_moisture_kg.push_back(critical);
    constants.moisture_scale_kg.push_back(std::max({water_kg, critical, 1e-3 * dry_mass}));
    dry.push_back(water_kg <= 0.0 ? 1 : 0);
  }
  // The last line against a silent wrong answer: a state that is not finite stops the run here,
  // naming the particle, rather than reaching the outputs and the books.
  void check_finite(double t_end) const {
    for (std::size_t i = 0; i < size(); ++i) {
      const double H = block(i)[StateLayout::enthalpy], m = moisture_of(i);
      if (std::isfinite(H) && std::isfinite(m) && std::isfinite(temperature[i])) continue;
      throw std::runtime_error(fmt::format(
          "particle {} (diameter {:.4g} m) has enthalpy {} J and moisture {} kg at t = {:.6g} s: its heat and "
          "moisture balance broke down in this window (try a smaller [run] window_s or [integrator] rtol)",
          i, constants.diameter_m[i], H, m, t_end));
    }
  }
  // The external heat is booked as W dt per window (ThermalLedger, the walls' books), and the ODE
  // must apply exactly that: a multistep integrator whose history straddles the jump of W between
  // windows integrates a different amount (BDF order q > 1 weighs the old W in), a leak of 3.6e-6 of
  // the energy exchanged in a hot rotating drum (issue 13, item 5). The gas heat and vapour are
  // accumulators of the same ODE and close whatever the history. So a batch whose external heat
  // changed restarts its integrator.
  void restart_where_external_heat_changed(std::span<const double> external_heat_W) {
    const auto& previous = window.external_heat_W;
    for (std::size_t i = 0; i < size(); ++i) {
      const double now = i < external_heat_W.size() ? external_heat_W[i] : 0.0;
      const double before = i < previous.size() ? previous[i] : 0.0;
      if (now != before) mark_changed(i);
    }
  }
  void integrate_batches(double t, double dt);
  void clear_exchange() {
    const std::size_t n = size(), with_drying = layout.drying ? n : 0;
    exchange.heat_from_gas_J.assign(n, 0.0);
    exchange.external_heat_J.assign(n, 0.0);
    exchange.vapour_released_kg.assign(with_drying, 0.0);
    exchange.vapour_enthalpy_J.assign(with_drying, 0.0);
  }
  void record_exchange(std::span<const double> start_state, double dt);
  [[nodiscard]] std::vector<ThermalCore::HeldArray> arrays() const;
};

std::vector<ThermalCore::HeldArray> ThermalCore::Impl::arrays() const {
  std::vector<HeldArray> out;
  auto add = [&out](std::string name, std::size_t bytes) {
    if (bytes > 0) out.push_back({std::move(name), bytes});
  };
  for (const auto& [name, column] : constant_columns(layout)) add(std::string(name), bytes_of(constants.*column));
  add("dried_out", bytes_of(dry));
  add("state", bytes_of(state));
  add("temperature_K", bytes_of(temperature));
  add("moisture_kg", bytes_of(moisture));
  for (const auto& [name, column] : window_columns(models)) add("window." + std::string(name), bytes_of(window.*column));
  add("exchange.heat_from_gas_J", bytes_of(exchange.heat_from_gas_J));
  add("exchange.external_heat_J", bytes_of(exchange.external_heat_J));
  add("exchange.vapour_released_kg", bytes_of(exchange.vapour_released_kg));
  add("exchange.vapour_enthalpy_J", bytes_of(exchange.vapour_enthalpy_J));
  return out;
}

void ThermalCore::Impl::integrate_batches(double t, double dt) {
  const std::size_t n = size(), B = models.batch_size;
  const std::size_t batches = (n + B - 1) / B;
  while (integrators.size() > batches) {
    retired_stats += integrators.back()->stats();
    integrators.pop_back();
  }
  while (integrators.size() < batches) integrators.push_back(models.integrator->make());
  batch_changed.resize(batches, 1);
  const double rtol = models.integrator->relative_tolerance();
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) if (batches > 1)
  for (std::size_t b = 0; b < batches; ++b) {
    try {
      const std::size_t first = b * B, count = std::min(B, n - first);
      ThermalBatch batch(models, constants, window, dry, first, count, rtol);
      if (batch_changed[b]) integrators[b]->reset();
      integrators[b]->integrate(batch, t, t + dt, {block(first), count * states()});
      batch_changed[b] = 0;
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

void ThermalCore::Impl::record_exchange(std::span<const double> start, double dt) {
  const std::size_t n = size(), s = states();
  auto& e = exchange;
  e.heat_from_gas_J.resize(n);
  e.external_heat_J.resize(n);
  e.vapour_released_kg.assign(layout.drying ? n : 0, 0.0);
  e.vapour_enthalpy_J.assign(layout.drying ? n : 0, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double* now = block(i);
    const double* before = start.data() + i * s;
    e.heat_from_gas_J[i] = now[layout.heat_from_gas()] - before[layout.heat_from_gas()];
    e.external_heat_J[i] = window.external_heat_W[i] * dt;
    if (!layout.drying) continue;
    e.vapour_released_kg[i] = before[StateLayout::moisture] - now[StateLayout::moisture];
    e.vapour_enthalpy_J[i] = now[layout.vapour_enthalpy()] - before[layout.vapour_enthalpy()];
  }
}

ThermalCore::ThermalCore(const SceneFile& scene) : impl_(std::make_unique<Impl>(scene)) {}
ThermalCore::~ThermalCore() = default;
ThermalCore::ThermalCore(ThermalCore&&) noexcept = default;
ThermalCore& ThermalCore::operator=(ThermalCore&&) noexcept = default;

std::size_t ThermalCore::size() const noexcept { return impl_->size(); }

namespace {

struct InitialWater {
  double dry_mass_kg = 0, moisture_kg = 0;
};

// A particle's dry mass and water at insertion; refuses more water than its pores hold.
InitialWater initial_water(const Material& mat, bool drying, const ParticleSpec& spec) {
  static const double rho_water = water::saturated_liquid_density(293.15);  // of the pores and droplets
  const double volume = constants::pi / 6.0 * std::pow(spec.diameter_m, 3);
  const double dry_mass = mat.dry_density_kg_per_m3 * volume;
  double moisture = 0.0;
  if (drying) moisture = mat.is_droplet() ? volume * rho_water : spec.moisture_dry_basis * dry_mass;
  const double pore_water = pore_water_kg(mat, spec.diameter_m);
  if (!mat.is_droplet() && drying && moisture > pore_water * (1 + 1e-12))
    throw std::invalid_argument(fmt::format(
        "a particle of {:.4g} m with moisture {:.4g} kg/kg (dry basis) holds {:.4g} kg of water, more than its pores "
        "take ({:.4g} kg at [material] porosity = {:.3g}); lower the moisture or raise the porosity",
        spec.diameter_m, spec.moisture_dry_basis, moisture, pore_water, mat.porosity));
  return {dry_mass, moisture};
}

}  // namespace

void ThermalCore::check(const ParticleSpec& spec) const {
  (void)initial_water(impl_->models.material, impl_->layout.drying, spec);
}

void ThermalCore::append(const ParticleSpec& spec) {
  auto& im = *impl_;
  const Material& mat = im.models.material;
  const auto [dry_mass, moisture] = initial_water(mat, im.layout.drying, spec);
  im.constants.dry_mass_kg.push_back(dry_mass);
  im.constants.diameter_m.push_back(spec.diameter_m);
  if (im.layout.drying) im.append_moisture_constants(moisture, dry_mass);
  const double H = enthalpy_at(spec.temperature_K, dry_mass, moisture, mat.solid_heat_capacity_J_per_kgK);
  im.state.insert(im.state.end(), im.states(), 0.0);
  double* b = im.block(im.size() - 1);
  b[StateLayout::enthalpy] = H;
  if (im.layout.drying) b[StateLayout::moisture] = moisture;
  im.mark_changed(im.size() - 1);
  im.temperature.push_back(0.0);
  if (im.layout.drying) im.moisture.push_back(0.0);
  im.refresh_view(im.size() - 1);
}

void ThermalCore::swap_remove(std::size_t i) {
  auto& im = *impl_;
  const std::size_t last = im.size() - 1;
  if (i > last) throw std::out_of_range("ThermalCore::swap_remove: no such particle");
  std::copy(im.block(last), im.block(last) + im.states(), im.block(i));
  for (const auto& [name, column] : constant_columns(im.layout)) {
    auto& v = im.constants.*column;
    v[i] = v[last];
    v.pop_back();
  }
  if (im.layout.drying) {
    im.dry[i] = im.dry[last];
    im.dry.pop_back();
  }
  im.state.resize(last * im.states());
  im.mark_changed(i);
  im.mark_changed(last);
  im.temperature.pop_back();
  if (im.layout.drying) im.moisture.pop_back();
  if (i < last) im.refresh_view(i);
}

void ThermalCore::advance(double t, double dt, std::span<const GasSample> gas, std::span<const double> external_heat_W) {
  auto& im = *impl_;
  const std::size_t n = im.size();
  if (!gas.empty() && gas.size() != n)
    throw std::invalid_argument(fmt::format("ThermalCore::advance: {} gas samples for {} particles", gas.size(), n));
  if (!external_heat_W.empty() && external_heat_W.size() != n)
    throw std::invalid_argument(fmt::format("ThermalCore::advance: {} heat inputs for {} particles",
                                            external_heat_W.size(), n));
  if (n == 0 || dt <= 0) {  // nothing exchanged (not the last window's exchange again)
    im.clear_exchange();
    return;
  }
  im.restart_where_external_heat_changed(external_heat_W);
  fill_window_constants(im.models, im.constants, im.temperature, gas, external_heat_W, im.window);
  const std::vector<double> start = im.state;
  im.integrate_batches(t, dt);
  im.record_exchange(start, dt);
  im.refresh_views();
  im.check_finite(t + dt);
  im.warnings.check(im.view(), t + dt);
}

std::span<const double> ThermalCore::temperature_K() const { return impl_->temperature; }
std::span<const double> ThermalCore::moisture_kg() const { return impl_->moisture; }
std::span<const double> ThermalCore::dry_mass_kg() const { return impl_->constants.dry_mass_kg; }
std::span<const double> ThermalCore::diameter_m() const { return impl_->constants.diameter_m; }
double ThermalCore::mass_kg(std::size_t i) const { return impl_->constants.dry_mass_kg[i] + impl_->moisture_of(i); }
const WindowExchange& ThermalCore::exchange() const { return impl_->exchange; }
const Material& ThermalCore::material() const { return impl_->models.material; }
bool ThermalCore::has_drying() const { return impl_->layout.drying; }
bool ThermalCore::has_gas_heat_transfer() const { return impl_->models.heat_transfer != nullptr; }
bridge::FieldUse ThermalCore::exchanged_fields() const { return impl_->models.exchanged_fields(); }

double ThermalCore::enthalpy_J(std::size_t i) const { return impl_->block(i)[StateLayout::enthalpy]; }

bool ThermalCore::evaporated(std::size_t i) const { return impl_->evaporated(i); }

Regime ThermalCore::regime(std::size_t i) const {
  const auto& im = *impl_;
  const double m = im.moisture_of(i);
  if (im.evaporated(i)) return Regime::evaporated;
  if (!im.layout.drying || im.dry[i] || m <= 0.0) return Regime::dry;
  if (im.models.drying->has_falling_rate() && m < im.constants.critical_moisture_kg[i]) return Regime::receding_core;
  return Regime::wet_surface;
}

double ThermalCore::surface_water_kg(std::size_t i) const {
  const auto& im = *impl_;
  if (!im.layout.drying || im.evaporated(i) || im.dry[i]) return 0.0;
  const double m = std::max(im.moisture_of(i), 0.0);
  if (!im.models.drying->has_falling_rate()) return m;
  return std::max(m - im.constants.critical_moisture_kg[i], 0.0);
}

std::vector<ThermalCore::HeldArray> ThermalCore::arrays() const { return impl_->arrays(); }

double ThermalCore::bytes_per_particle() const {
  if (size() == 0) return 0.0;
  std::size_t total = 0;
  for (const auto& a : arrays()) total += a.bytes;
  return static_cast<double>(total) / static_cast<double>(size());
}

restart::Arrays ThermalCore::saved() const {
  const auto& im = *impl_;
  restart::Arrays out{{"state", im.state}, {"dried_out", {im.dry.begin(), im.dry.end()}}};
  for (const auto& [name, column] : constant_columns(im.layout)) out[std::string(name)] = im.constants.*column;
  return out;
}

void ThermalCore::restore(const restart::Arrays& saved) {
  auto& im = *impl_;
  const auto mass = saved.find("dry_mass_kg");
  if (mass == saved.end()) throw std::runtime_error("restart file: no particle thermal state");
  const std::size_t n = mass->second.size();
  for (const auto& [name, column] : constant_columns(im.layout)) im.constants.*column = restart::take(saved, std::string(name), n);
  im.state = restart::take(saved, "state", n * im.states());
  const auto& dry = restart::take(saved, "dried_out", im.layout.drying ? n : 0);
  im.dry.assign(dry.begin(), dry.end());
  im.refresh_views();
  restart_integrators();
}

void ThermalCore::restart_integrators() { std::fill(impl_->batch_changed.begin(), impl_->batch_changed.end(), 1); }

IntegrationStats ThermalCore::integration_stats() const {
  IntegrationStats total = impl_->retired_stats;
  for (const auto& integrator : impl_->integrators) total += integrator->stats();
  return total;
}

}  // namespace kiln::particles
