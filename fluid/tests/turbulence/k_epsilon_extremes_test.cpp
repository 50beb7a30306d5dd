// k-epsilon (and, for y+, realizable k-epsilon and k-omega SST) at the edges of their use: the first cell from y+ = 1 (viscous sublayer) to y+ = 1000, and
// inlets with no turbulence and with 50 % intensity. Each must give finite velocities and positive k
// and epsilon; where an independent value exists it is checked too.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "turbulence/channel_support.hpp"

namespace kiln::fluid {
namespace {

// every closure with wall functions, from the same start
const std::vector<std::string> closures{"model = \"k_epsilon\"\ninitial_k_m2_s2 = 1.0\ninitial_epsilon_m2_s3 = 1.0",
                                        "model = \"realizable_k_epsilon\"\ninitial_k_m2_s2 = 1.0\ninitial_epsilon_m2_s3 = 1.0",
                                        "model = \"k_omega_sst\"\ninitial_k_m2_s2 = 1.0\ninitial_omega_1_s = 11.0"};

// y+ = 1000 in the first cell: its U+ is the log law's, ln(E y+)/kappa (the wall function's own
// statement at steady state, with u_tau fixed by the body force).
TEST(KEpsilonExtremes, FirstCellAtYPlus1000SitsOnTheLogLaw) {
  for (const auto& closure : closures) {
  const auto r = testing::run_turbulent_channel(10, 10000.0, closure, 60.0);
  ASSERT_TRUE(r.finite);
  EXPECT_GT(r.min_k, 0.0);
  EXPECT_GT(r.min_epsilon, 0.0);
  const double log_law = std::log(9.8 * r.y_plus[0]) / 0.41;
  std::printf("%s\n  y+ %.0f: U+ %.3f, log law %.3f\n", closure.c_str(), r.y_plus[0], r.u_plus[0], log_law);
  EXPECT_NEAR(r.u_plus[0], log_law, 0.05 * log_law) << closure;
  }
}

// y+ = 1 in the first cell (Re_tau = 10): the viscous sublayer's laminar shear; the flow stays finite
// and k, epsilon positive.
TEST(KEpsilonExtremes, FirstCellAtYPlus1StaysFiniteAndPositive) {
  for (const auto& closure : closures) {
  const auto r = testing::run_turbulent_channel(10, 10.0, closure, 60.0);
  ASSERT_TRUE(r.finite);
  EXPECT_GT(r.min_k, 0.0);
  EXPECT_GT(r.min_epsilon, 0.0);
  std::printf("%s\n  y+ %.2f: U+ %.3f, U_b+ %.3f\n", closure.c_str(), r.y_plus[0], r.u_plus[0], r.bulk_u_plus);
  // the flow cannot be faster than the laminar one (mu_t = 0) on the same mesh: plane Poiseuille,
  // U_b+ = Re_tau/3, plus the mesh's two second-order terms with h = delta/5 (the cell-centre mean of
  // a parabola, Re_tau h^2/24, and the wall gradient over half a cell, Re_tau h^2/8): 3.4
  const double h = 0.2;
  EXPECT_LE(r.bulk_u_plus, 10.0 * (1.0 / 3.0 + h * h / 24.0 + h * h / 8.0) * (1.0 + 1e-4)) << closure;  // 1e-4: not quite steady
  }
}

struct DuctRun {
  std::vector<double> x_m, k_centre;  // along the centre row
  double min_k = 0.0, min_epsilon = 0.0;
  bool finite = true;
};

// A plane duct 2 m long and 0.1 m high (ny cells), air-like gas at 10 m/s (Re_H = 6.7e4), inlet at
// x_min; `sides` the type of the y sides (wall, or symmetry for a free stream).
DuctRun duct(double intensity, const std::string& sides, int nx, int ny) {
  const std::string scene = fmt::format(R"({flow}[fluid.initial]
velocity_m_s = [10.0, 0.0, 0.0]
{grid}{gas}[fluid.turbulence]
model = "k_epsilon"
inlet_intensity = {I}
inlet_length_scale_m = 0.007
{bc})",
                                        fmt::arg("flow", testing::flow_only), fmt::arg("grid", testing::grid({2.0, 0.1, 0.01}, {nx, ny, 1})),
                                        fmt::arg("gas", testing::constant_gas(1.2, 1.8e-5)), fmt::arg("I", intensity),
                                        fmt::arg("bc", testing::boundaries({R"(type = "inlet", velocity_m_s = [10.0, 0.0, 0.0])",
                                                                            testing::outlet, sides, sides, testing::symmetry,
                                                                            testing::symmetry})));
  FluidSolver s(SceneFile::parse(scene));
  s.advance(0.0, 0.5);  // 2.5 passes through the duct: steady
  DuctRun r;
  const auto saved = s.restart_state();
  const auto& k = saved.at("turbulence_k");
  const auto& e = saved.at("turbulence_epsilon");
  const auto& l = s.grid().layout();
  r.min_k = r.min_epsilon = 1e300;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto p = static_cast<std::size_t>(l.at(i, j, 0));
      r.finite = r.finite && std::isfinite(k[p]) && std::isfinite(e[p]) && std::isfinite(s.state().u[0][p]);
      r.min_k = std::min(r.min_k, k[p]);
      r.min_epsilon = std::min(r.min_epsilon, e[p]);
      if (j == ny / 2) {
        r.x_m.push_back((i + 0.5) * 2.0 / nx);
        r.k_centre.push_back(k[p]);
      }
    }
  return r;
}

TEST(KEpsilonExtremes, InletWithoutTurbulenceStaysFiniteAndPositive) {
  const auto r = duct(0.0, testing::wall, 20, 10);
  ASSERT_TRUE(r.finite);
  EXPECT_GT(r.min_k, 0.0);
  EXPECT_GT(r.min_epsilon, 0.0);
  std::printf("I = 0: k on the centre row next to the inlet %.3g m2/s2\n", r.k_centre[0]);
}

// 50 % intensity into a uniform stream (symmetry sides: no shear, no production): k = 3/2 (0.5 x 10)^2
// = 37.5 m2/s2 and epsilon_0 = C_mu^3/4 k^3/2 / l enter and decay as homogeneous turbulence does in
// the model, d k/dt = -epsilon, d epsilon/dt = -C_2 epsilon^2/k, whose solution at t = x/U is
// k = k_0 (1 + (C_2 - 1) epsilon_0 t / k_0)^(-1/(C_2 - 1)). The split, frozen-coefficient sink is
// first order in the step: the error halves with the cell (and Courant step) size.
double worst_decay_error(int nx, double up_to_m) {
  const auto r = duct(0.5, testing::symmetry, nx, 1);
  EXPECT_TRUE(r.finite);
  EXPECT_GT(r.min_k, 0.0);
  EXPECT_GT(r.min_epsilon, 0.0);
  const double k0 = 37.5, e0 = std::pow(0.09, 0.75) * std::pow(k0, 1.5) / 0.007, c2 = 1.92;
  double worst = 0.0;
  for (std::size_t i = 0; i < r.x_m.size() && r.x_m[i] <= up_to_m; ++i) {
    const double exact = k0 * std::pow(1.0 + (c2 - 1.0) * e0 * (r.x_m[i] / 10.0) / k0, -1.0 / (c2 - 1.0));
    worst = std::max(worst, std::abs(r.k_centre[i] / exact - 1.0));
  }
  return worst;
}

TEST(KEpsilonExtremes, InletAtFiftyPercentIntensityDecaysAsHomogeneousTurbulence) {
  const double coarse = worst_decay_error(80, 1.0), fine = worst_decay_error(160, 1.0);
  std::printf("I = 0.5: worst error of k against homogeneous decay up to x = 1 m: %.2f %% (80 cells), %.2f %% (160)\n",
              100.0 * coarse, 100.0 * fine);
  EXPECT_LT(fine, 0.05);
  EXPECT_GT(coarse / fine, 1.7);  // first order
}

}  // namespace
}  // namespace kiln::fluid
