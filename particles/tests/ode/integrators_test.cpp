// The batch integrators (CVODE with the block solver, explicit and implicit Euler) on linear
// systems whose solutions are known in closed form: decay dy/dt = -k y (y = y0 exp(-k t)) and a
// stiff 2 x 2 system with eigenvalues -1 and -1000.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "ode/cvode_integrator.hpp"
#include "ode/fixed_step.hpp"

namespace kiln::particles {
namespace {

/// y' = A y per particle for a constant dynamic x dynamic matrix A, with one accumulator that
/// integrates the outflow -(sum of y'), so that sum(y) + accumulator stays at its start value.
/// An optional event: the first state falls through `root_level`.
class LinearBatch final : public OdeBatch {
 public:
  LinearBatch(std::size_t particles, std::vector<std::vector<double>> a) : n_(particles), a_(std::move(a)) {}

  double root_level = -1;  // < 0: no event
  std::vector<double> root_times_left;

  [[nodiscard]] std::size_t particles() const override { return n_; }
  [[nodiscard]] std::size_t states() const override { return a_.size() + 1; }
  [[nodiscard]] std::size_t dynamic_states() const override { return a_.size(); }

  void derivatives(std::span<const double> y, std::span<double> ydot) override {
    const std::size_t s = states(), d = dynamic_states();
    for (std::size_t p = 0; p < n_; ++p) {
      double outflow = 0;
      for (std::size_t r = 0; r < d; ++r) {
        double v = 0;
        for (std::size_t c = 0; c < d; ++c) v += a_[r][c] * y[p * s + c];
        ydot[p * s + r] = v;
        outflow -= v;
      }
      ydot[p * s + d] = outflow;
    }
  }
  void limited_derivatives(std::span<const double> y, std::span<const double>, double, std::span<double> ydot) override {
    derivatives(y, ydot);
  }
  void jacobian_block(std::size_t, std::span<const double>, std::span<double> jac) override {
    const std::size_t d = dynamic_states();
    for (std::size_t c = 0; c < d; ++c) {
      double column_sum = 0;
      for (std::size_t r = 0; r < d; ++r) {
        jac[r * d + c] = a_[r][c];
        column_sum += a_[r][c];
      }
      jac[d * d + c] = -column_sum;
    }
  }
  [[nodiscard]] std::size_t roots_per_particle() const override { return root_level < 0 ? 0 : 1; }
  void roots(std::span<const double> y, std::span<double> g) override {
    for (std::size_t p = 0; p < n_; ++p) g[p] = y[p * states()] - root_level;
  }
  bool on_root(std::size_t, std::size_t, int, double time_left_s, std::span<double>) override {
    root_times_left.push_back(time_left_s);
    return false;
  }
  bool after_step(std::size_t, std::span<double>) override { return false; }
  bool end_of_window(std::span<double>) override { return false; }
  void absolute_tolerances(std::span<double> atol) const override { std::fill(atol.begin(), atol.end(), 1e-12); }
  void constraints(std::span<double> c) const override { std::fill(c.begin(), c.end(), 0.0); }

 private:
  std::size_t n_;
  std::vector<std::vector<double>> a_;
};

std::vector<double> start(std::size_t particles, std::vector<double> per_particle) {
  std::vector<double> y;
  for (std::size_t p = 0; p < particles; ++p) y.insert(y.end(), per_particle.begin(), per_particle.end());
  return y;
}

const CvodeSettings tight{1e-9, 5, 100000, 0};

/// Integrates over `windows` windows of `window_s` each.
void run(BatchIntegrator& integrator, OdeBatch& batch, std::vector<double>& y, int windows, double window_s) {
  for (int w = 0; w < windows; ++w) integrator.integrate(batch, w * window_s, (w + 1) * window_s, y);
}

TEST(Cvode, DecayMatchesTheExponentialOverManyWindows) {
  for (const double k : {1.0, 2.0, 5.0}) {
    LinearBatch batch(4, {{-k}});
    auto y = start(4, {1.0, 0.0});
    auto cvode = CvodeFactory(tight).make();
    run(*cvode, batch, y, 10, 0.2);
    for (std::size_t p = 0; p < 4; ++p) {
      EXPECT_NEAR(y[2 * p] / std::exp(-2.0 * k), 1.0, 1e-6) << "k = " << k;
      EXPECT_NEAR(y[2 * p] + y[2 * p + 1], 1.0, 1e-9) << "the accumulator books what left";
    }
    EXPECT_GT(cvode->stats().steps, 0);
    EXPECT_GT(cvode->stats().jacobian_evaluations, 0);
  }
}

TEST(Cvode, LocatesTheHalfLifeAsARoot) {
  const double k = 3.0;
  LinearBatch batch(1, {{-k}});
  batch.root_level = 0.5;
  auto y = start(1, {1.0, 0.0});
  auto cvode = CvodeFactory(tight).make();
  cvode->integrate(batch, 0.0, 1.0, y);
  ASSERT_EQ(batch.root_times_left.size(), 1u);
  EXPECT_NEAR(1.0 - batch.root_times_left[0], std::log(2.0) / k, 1e-6);  // y0 exp(-k t) = y0 / 2
  EXPECT_EQ(cvode->stats().root_stops, 1);
}

// The stiff system y' = A y, A = [[a, b], [b, a]] with a = -500.5, b = 499.5: eigenvalues a + b = -1
// (eigenvector (1, 1)) and a - b = -1000 (eigenvector (1, -1)). From y0 = (2, 0):
// y1 = exp(-t) + exp(-1000 t), y2 = exp(-t) - exp(-1000 t).
const std::vector<std::vector<double>> stiff{{-500.5, 499.5}, {499.5, -500.5}};

TEST(Cvode, StiffSystemMatchesTheEigenSolution) {
  LinearBatch batch(2, stiff);
  auto y = start(2, {2.0, 0.0, 0.0});
  auto cvode = CvodeFactory(tight).make();
  double t_start = 0;
  for (const double t_end : {0.001, 0.01, 1.0}) {  // inside, at the end of and after the fast transient
    cvode->integrate(batch, t_start, t_end, y);
    t_start = t_end;
    const double slow = std::exp(-t_end), fast = std::exp(-1000 * t_end);
    for (std::size_t p = 0; p < 2; ++p) {
      EXPECT_NEAR(y[3 * p], slow + fast, 1e-6 * (slow + fast)) << "t = " << t_end;
      EXPECT_NEAR(y[3 * p + 1], slow - fast, 1e-6 * (slow + fast)) << "t = " << t_end;
    }
  }
  // BDF steps over the fast mode once it has decayed: far fewer steps than 1 s / (2 / 1000 s).
  EXPECT_LT(cvode->stats().steps, 500);
}

// Forward Euler multiplies by (1 - k h) per step, backward Euler divides by (1 + k h): the exact
// discrete solutions of the two methods, and their errors against exp(-k t) halve with h.
TEST(FixedStep, EulerStepsAreTheExactDiscreteSolutions) {
  const double k = 2.0, window = 0.5;
  for (const bool implicit : {false, true}) {
    for (const double h : {0.05, 0.025}) {
      LinearBatch batch(3, {{-k}});
      auto y = start(3, {1.0, 0.0});
      auto euler = FixedStepFactory(FixedStepSettings{h, implicit}).make();
      run(*euler, batch, y, 2, window);
      const double n = 2 * window / h;
      const double discrete = implicit ? std::pow(1 + k * h, -n) : std::pow(1 - k * h, n);
      for (std::size_t p = 0; p < 3; ++p) {
        EXPECT_NEAR(y[2 * p], discrete, 1e-9 * discrete) << (implicit ? "implicit" : "explicit") << " h = " << h;
        EXPECT_NEAR(y[2 * p] + y[2 * p + 1], 1.0, 1e-14) << "linear invariant to round-off";
      }
      EXPECT_EQ(euler->stats().steps, static_cast<std::int64_t>(std::lround(n)));
    }
  }
}

TEST(FixedStep, EulerIsFirstOrder) {
  const double k = 2.0, t = 1.0, exact = std::exp(-k * t);
  for (const bool implicit : {false, true}) {
    std::vector<double> error;
    for (const double h : {0.02, 0.01, 0.005}) {
      LinearBatch batch(1, {{-k}});
      auto y = start(1, {1.0, 0.0});
      FixedStepFactory(FixedStepSettings{h, implicit}).make()->integrate(batch, 0, t, y);
      error.push_back(std::abs(y[0] - exact));
    }
    EXPECT_NEAR(error[0] / error[1], 2.0, 0.05) << (implicit ? "implicit" : "explicit");
    EXPECT_NEAR(error[1] / error[2], 2.0, 0.05) << (implicit ? "implicit" : "explicit");
  }
}

TEST(FixedStep, ExplicitEulerRefusesAStepBeyondItsStabilityLimit) {
  // the fastest rate the check sees is |A_00| = 500.5 /s: stable only for h <= 2 / 500.5 = 4.0e-3 s
  LinearBatch batch(1, stiff);
  auto y = start(1, {2.0, 0.0, 0.0});
  auto coarse = FixedStepFactory(FixedStepSettings{0.01, false}).make();
  EXPECT_THROW(coarse->integrate(batch, 0, 0.1, y), std::runtime_error);
  auto fine = FixedStepFactory(FixedStepSettings{1e-3, false}).make();
  EXPECT_NO_THROW(fine->integrate(batch, 0, 0.1, y));
}

TEST(FixedStep, ImplicitEulerStaysStableOnTheStiffSystem) {
  // backward Euler on the eigen-components: u_n = u0 / (1 + h)^n, v_n = v0 / (1 + 1000 h)^n
  const double h = 0.1;
  LinearBatch batch(1, stiff);
  auto y = start(1, {2.0, 0.0, 0.0});
  FixedStepFactory(FixedStepSettings{h, true}).make()->integrate(batch, 0, 1.0, y);
  const double u = 2.0 / std::pow(1 + h, 10), v = 2.0 / std::pow(1 + 1000 * h, 10);
  EXPECT_NEAR(y[0], 0.5 * (u + v), 1e-8);
  EXPECT_NEAR(y[1], 0.5 * (u - v), 1e-8);
  EXPECT_NEAR(y[0] + y[1] + y[2], 2.0, 1e-13);
}

}  // namespace
}  // namespace kiln::particles
