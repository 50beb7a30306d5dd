// One window of sources, against the particles' own totals: every quantity the particles exchange
// reaches the cells exactly (to round-off), across sub-steps, moving particles, solid cells,
// insertions and removals; the gas seen by each particle is the same-weight interpolation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <omp.h>
#include <random>

#include "coupling/exchange_fields.hpp"
#include "drag/drag_law.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles::coupling {
namespace {

constexpr double pi = 3.14159265358979323846;

struct Bed {
  bridge::CartesianBlock cells = bridge::make_block({0, 0, 0}, {4e-3, 4e-3, 4e-3}, {5, 4, 6});
  std::vector<double> u, rho, mu, T, Y;
  Bed() {
    cells.solid[3] = cells.solid[17] = cells.solid[60] = 1;
    const std::size_t n = 120;
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> r(0.0, 1.0);
    for (std::size_t c = 0; c < n; ++c) {
      u.insert(u.end(), {0.3 * r(rng), -0.2 * r(rng), 1.0 + r(rng)});
      rho.push_back(1.1 + 0.1 * r(rng));
      mu.push_back(1.8e-5 + 2e-6 * r(rng));
      T.push_back(350 + 20 * r(rng));
      Y.push_back(0.01 * r(rng));
    }
  }
  GasOnCells gas() const {
    using enum bridge::FieldId;
    GasOnCells g;
    g[gas_velocity] = u, g[gas_temperature] = T, g[vapour_mass_fraction] = Y, g[gas_density] = rho, g[gas_viscosity] = mu;
    return g;
  }
};

std::unique_ptr<DragLaw> wen_yu() {
  const auto scene = SceneFile::parse("[drag]\nmodel = \"huilin_gidaspow\"\n");
  return select<DragLaw>(drag_laws(), "drag", scene.table("drag"));
}

TEST(WindowCoupling, EverythingExchangedReachesTheCellsExactly) {
  Bed bed;
  const auto loc = make_locator(bed.cells);
  const auto law = wen_yu();
  WindowCoupling wc(*loc, {law.get(), false, 0.3}, 4);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> r(0.0, 1.0);
  std::vector<Vec3> x(300), v(300);
  std::vector<double> d(300);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = {0.02 * r(rng), 0.016 * r(rng), 0.024 * r(rng)};
    v[i] = {r(rng) - 0.5, r(rng) - 0.5, 2 * r(rng) - 1};
    d[i] = 1e-3 + 1e-3 * r(rng);
  }
  const long steps = 13;
  const double dt = 1e-3, dT = steps * dt;
  wc.begin_window(bed.gas(), x, d, steps);
  std::vector<Vec3> f(x.size());
  Vec3 impulse;
  for (long k = 0; k < steps; ++k) {
    if (k == 5) {  // an outlet takes particle 7, an inlet adds two
      x[7] = x.back(), v[7] = v.back(), d[7] = d.back();
      x.pop_back(), v.pop_back(), d.pop_back();
      wc.swap_remove(7);
      for (int j = 0; j < 2; ++j) x.push_back({0.01, 0.008, 0.001}), v.push_back({0, 0, 3}), d.push_back(2e-3);
      wc.append(2);
    }
    f.resize(x.size());
    wc.substep(x, v, d, dt, f);
    // The force is beta (u_g - u_p) with u_g interpolated with the particle's weights.
    WeightTable w;
    loc->weights(x, w);
    for (std::size_t i = 0; i < x.size(); i += 37) {
      const Vec3 ug{w.interpolate(i, bed.u, 3, 0), w.interpolate(i, bed.u, 3, 1), w.interpolate(i, bed.u, 3, 2)};
      const Vec3 expected = wc.last_beta()[i] * (ug - v[i]);
      EXPECT_NEAR(norm(f[i] - expected), 0.0, 1e-12 * norm(expected));
    }
    for (const auto& fi : f) impulse += fi * dt;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += v[i] * dt;
  }
  // Made-up thermal exchange of the window (signs of both kinds).
  WindowExchange e;
  for (std::size_t i = 0; i < x.size(); ++i) {
    e.heat_from_gas_J.push_back(1e-3 * (r(rng) - 0.3));
    e.external_heat_J.push_back(0.0);
    e.vapour_released_kg.push_back(1e-7 * (r(rng) - 0.1));
    e.vapour_enthalpy_J.push_back(2.6e6 * e.vapour_released_kg.back());
  }
  wc.add_exchange(e);
  std::map<std::string, std::vector<double>, std::less<>> fields;
  for (const char* name : {"solid_volume_fraction", "heat_source", "vapour_source", "vapour_enthalpy_source",
                           "drag_coefficient"})
    fields[name].assign(loc->cells(), 0.0);
  fields["drag_momentum_explicit"].assign(3 * loc->cells(), 0.0);
  const auto sent = write_sources(wc, dT, bed.u, [&](bridge::FieldId id) { return std::span<double>(fields.find(bridge::name_of(id))->second); });
  const auto& p = wc.totals();
  EXPECT_NEAR(sent.volume_time / p.volume_time, 1.0, 1e-13);
  double heat = 0, vap = 0, vh = 0, abs_heat = 0;
  for (std::size_t i = 0; i < e.heat_from_gas_J.size(); ++i) {
    heat -= e.heat_from_gas_J[i], vap += e.vapour_released_kg[i], vh += e.vapour_enthalpy_J[i];
    abs_heat += std::abs(e.heat_from_gas_J[i]);
  }
  EXPECT_NEAR(sent.heat_J, heat, 1e-13 * abs_heat);
  EXPECT_NEAR(sent.vapour_kg / vap, 1.0, 1e-12);
  EXPECT_NEAR(sent.vapour_enthalpy_J / vh, 1.0, 1e-12);
  // Momentum: the gas gets exactly what the particles got, with the opposite sign.
  EXPECT_NEAR(norm(sent.momentum_to_gas + impulse), 0.0, 1e-12 * p.drag_impulse_scale);
  EXPECT_NEAR(norm(p.drag_impulse - impulse), 0.0, 1e-13 * p.drag_impulse_scale);
  for (std::size_t c : {3u, 17u, 60u})
    for (const auto& [name, values] : fields) {
      const std::size_t comps = values.size() / loc->cells();
      for (std::size_t k = 0; k < comps; ++k) EXPECT_EQ(values[comps * c + k], 0.0) << name << " on solid cell " << c;
    }
  // Window average of the solid fraction: sum V_p dt / (V_c dT) summed over cells = mean particle volume / V_c.
  double phi_total = 0;
  for (double phi : fields["solid_volume_fraction"]) phi_total += phi * 64e-9 * dT;
  EXPECT_NEAR(phi_total / p.volume_time, 1.0, 1e-13);
}

// The per-particle work of a sub-step runs on several threads and the sums over particles are added
// in particle order, so one thread and two give the same forces, cell sums and totals bit for bit
// (6,000 particles: above the size that goes parallel; some outside the cells, counted once each).
TEST(WindowCoupling, TwoThreadsGiveTheSameSumsBitForBit) {
  struct Result {
    std::vector<Vec3> force;
    std::vector<GasSample> samples;
    CellSums sums;
    ParticleTotals totals;
    std::size_t outside = 0;
  };
  Bed bed;
  std::vector<double> grad_p(3 * bed.rho.size());
  for (std::size_t k = 0; k < grad_p.size(); ++k) grad_p[k] = -9.81 * static_cast<double>(k % 7);
  const auto law = wen_yu();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    const auto loc = make_locator(bed.cells);
    WindowCoupling wc(*loc, {law.get(), true, 0.3});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> r(0.0, 1.0);
    std::vector<Vec3> x(6000), v(6000), f(6000);
    std::vector<double> d(6000);
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = {0.022 * r(rng) - 0.001, 0.016 * r(rng), 0.024 * r(rng)};  // about 4.5 % beyond x = 0 and 0.02 m
      v[i] = {r(rng) - 0.5, r(rng) - 0.5, 2 * r(rng) - 1};
      d[i] = 5e-4 + 5e-4 * r(rng);
    }
    GasOnCells gas = bed.gas();
    gas[bridge::FieldId::gas_pressure_gradient] = grad_p;
    wc.begin_window(gas, x, d, 5);
    for (int k = 0; k < 5; ++k) {
      wc.substep(x, v, d, 1e-4, f);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += v[i] * 1e-4;
    }
    std::vector<GasSample> samples(x.size());
    wc.gas_samples(samples);
    WindowExchange e;
    for (std::size_t i = 0; i < x.size(); ++i) {
      e.heat_from_gas_J.push_back(1e-3 * (r(rng) - 0.3));
      e.external_heat_J.push_back(0.0);
    }
    wc.add_exchange(e);
    return Result{f, samples, wc.sums(), wc.totals(), loc->outside_count()};
  };
  const Result one = run(1), two = run(2);
  omp_set_num_threads(1);
  EXPECT_GT(one.outside, 0u);
  EXPECT_EQ(one.outside, two.outside);
  for (std::size_t i = 0; i < one.force.size(); ++i) {
    ASSERT_EQ(one.force[i].x, two.force[i].x) << i;
    ASSERT_EQ(one.force[i].y, two.force[i].y) << i;
    ASSERT_EQ(one.force[i].z, two.force[i].z) << i;
    ASSERT_EQ(one.samples[i].temperature_K, two.samples[i].temperature_K) << i;
    ASSERT_EQ(one.samples[i].slip_speed_m_per_s, two.samples[i].slip_speed_m_per_s) << i;
    ASSERT_EQ(one.samples[i].porosity, two.samples[i].porosity) << i;
  }
  EXPECT_EQ(one.sums.heat_J, two.sums.heat_J);
  EXPECT_EQ(one.totals.drag_impulse_scale, two.totals.drag_impulse_scale);
  EXPECT_EQ(one.sums.volume_time, two.sums.volume_time);
  EXPECT_EQ(one.sums.beta_time, two.sums.beta_time);
  EXPECT_EQ(one.sums.beta_u_time, two.sums.beta_u_time);
  EXPECT_EQ(one.totals.drag_impulse.x, two.totals.drag_impulse.x);
  EXPECT_EQ(one.totals.drag_impulse.y, two.totals.drag_impulse.y);
  EXPECT_EQ(one.totals.drag_impulse.z, two.totals.drag_impulse.z);
  EXPECT_EQ(one.totals.volume_time, two.totals.volume_time);
}

// Without a drag law only the volume x time sums are added (in parallel above 2,048 particles):
// the same bit for bit on one thread and two, and their total is the particles' volume x time.
TEST(WindowCoupling, VolumeSumsWithoutDragAreTheSameOnTwoThreads) {
  Bed bed;
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    const auto loc = make_locator(bed.cells);
    WindowCoupling wc(*loc, {}, 0);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> r(0.0, 1.0);
    std::vector<Vec3> x(5000), v(5000), f(5000);
    std::vector<double> d(5000, 1e-3);
    for (auto& p : x) p = {0.02 * r(rng), 0.016 * r(rng), 0.024 * r(rng)};
    wc.begin_window(bed.gas(), x, d, 2);
    wc.substep(x, v, d, 1e-4, f);
    wc.substep(x, v, d, 1e-4, f);
    return std::pair{wc.sums().volume_time, wc.totals().volume_time};
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(1);
  EXPECT_EQ(one.first, two.first);
  double cells = 0;
  for (double c : two.first) cells += c;
  const double expected = 5000 * 2 * 1e-4 * std::numbers::pi / 6 * 1e-9;
  EXPECT_NEAR(two.second, expected, 1e-12 * expected);
  EXPECT_NEAR(cells, expected, 1e-12 * expected);
}

// A heat-only exchange (no vapour arrays, as a core without [drying] has) keeps no vapour sums on
// the cells; a drying exchange in the next window sizes them again.
TEST(WindowCoupling, AHeatOnlyExchangeKeepsNoVapourSumsOnTheCells) {
  Bed bed;
  const auto loc = make_locator(bed.cells);
  WindowCoupling wc(*loc, {}, 2);
  const std::vector<Vec3> x{{0.001, 0.001, 0.001}, {0.003, 0.002, 0.003}}, v(2);
  const std::vector<double> d{1e-3, 1e-3};
  std::vector<Vec3> f(2);
  auto window = [&](const WindowExchange& e) {
    wc.begin_window(bed.gas(), x, d, 1);
    wc.substep(x, v, d, 1e-3, f);
    wc.add_exchange(e);
  };
  window({{1e-3, 2e-3}, {0.0, 0.0}, {}, {}});
  EXPECT_TRUE(wc.sums().vapour_kg.empty());
  EXPECT_TRUE(wc.sums().vapour_enthalpy_J.empty());
  EXPECT_EQ(wc.sums().heat_J.size(), loc->cells());
  // A sink that takes vapour anyway gets zeros, not stale or missing values.
  std::vector<double> vapour(loc->cells(), 7.0);
  const auto sent = write_sources(wc, 1e-3, {}, [&](bridge::FieldId id) {
    return id == bridge::FieldId::vapour_source ? std::span<double>(vapour) : std::span<double>{};
  });
  EXPECT_EQ(sent.vapour_kg, 0.0);
  EXPECT_EQ(*std::ranges::max_element(vapour), 0.0);
  window({{1e-3, 2e-3}, {0.0, 0.0}, {1e-7, 3e-7}, {0.26, 0.78}});
  EXPECT_EQ(wc.sums().vapour_kg.size(), loc->cells());
  EXPECT_NEAR(wc.totals().vapour_kg, 4e-7, 1e-20);
}

TEST(WindowCoupling, GasSampleIsTheSameWeightInterpolationAndSlipIsAveraged) {
  Bed bed;
  const auto loc = make_locator(bed.cells);
  WindowCoupling wc(*loc, {}, 8);
  std::vector<Vec3> x{{0.005, 0.006, 0.011}}, v{{0.0, 0.0, 0.5}};
  const std::vector<double> d{2e-3};
  wc.begin_window(bed.gas(), x, d, 8);
  std::vector<Vec3> f(1);
  double T_expected = 0, slip_expected = 0;
  WeightTable w;
  for (int k = 0; k < 8; ++k) {
    wc.substep(x, v, d, 1e-3, f);
    loc->weights(x, w);
    T_expected += w.interpolate(0, bed.T) / 8;
    const Vec3 ug{w.interpolate(0, bed.u, 3, 0), w.interpolate(0, bed.u, 3, 1), w.interpolate(0, bed.u, 3, 2)};
    slip_expected += norm(ug - v[0]) / 8;
    x[0] += Vec3{1e-3, 0, 0};  // one quarter cell per sub-step: crosses a face
  }
  std::vector<GasSample> g(1);
  wc.gas_samples(g);
  EXPECT_NEAR(g[0].temperature_K, T_expected, 1e-11);
  EXPECT_NEAR(g[0].slip_speed_m_per_s, slip_expected, 1e-13);
  EXPECT_DOUBLE_EQ(g[0].pressure_Pa, 101325.0);  // no gas_pressure field: standard pressure
  // Porosity from the window-start solid fraction: one particle of pi/6 (2 mm)^3 in 64 mm3 cells.
  EXPECT_GT(g[0].porosity, 1.0 - pi / 6 * 8e-9 / 64e-9);
  EXPECT_LT(g[0].porosity, 1.0);
}

TEST(WindowCoupling, PressureGradientForceActsOnTheParticlesOnly) {
  Bed bed;
  const auto loc = make_locator(bed.cells);
  const auto law = wen_yu();
  std::vector<double> grad_p(3 * loc->cells());
  for (std::size_t c = 0; c < loc->cells(); ++c) grad_p[3 * c + 2] = -1.2 * 9.81;  // hydrostatic air
  auto gas = bed.gas();
  gas[bridge::FieldId::gas_pressure_gradient] = grad_p;
  WindowCoupling with(*loc, {law.get(), true, 0.3}), without(*loc, {law.get(), false, 0.3});
  const std::vector<Vec3> x{{0.009, 0.007, 0.013}}, v{{0, 0, 0.1}};
  const std::vector<double> d{2e-3};
  std::vector<Vec3> f1(1), f0(1);
  with.begin_window(gas, x, d, 1), without.begin_window(gas, x, d, 1);
  with.substep(x, v, d, 1e-3, f1), without.substep(x, v, d, 1e-3, f0);
  // The difference is the buoyancy -V_p grad p (rocky seed eq. 17) ...
  EXPECT_NEAR(f1[0].z - f0[0].z, pi / 6 * 8e-9 * 1.2 * 9.81, 1e-18);
  EXPECT_EQ(f1[0].x, f0[0].x);
  // ... which the gas does not get back through the drag fields (it carries -eps grad p itself).
  EXPECT_EQ(with.sums().beta_u_time, without.sums().beta_u_time);
  EXPECT_EQ(with.totals().drag_impulse, without.totals().drag_impulse);
}

}  // namespace
}  // namespace kiln::particles::coupling
