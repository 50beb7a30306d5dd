// The pressure solver against manufactured solutions of the Poisson equation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "linear_solvers/multigrid.hpp"

namespace kiln::fluid {
namespace {

using std::numbers::pi;

// -lap(phi) = 2 pi^2 sin(pi x) sin(pi y) on the unit square, phi = 0 on the boundary:
// phi = sin(pi x) sin(pi y). Dirichlet faces sit half a cell from the boundary cell centres.
double dirichlet_error(int n, int* iterations) {
  const Layout l = Layout::make({n, n, 1}, 1);
  PressureSolver solver(l, {false, false, false}, MultigridSettings{.relative_tolerance = 1e-12});
  auto& K = solver.coefficients();
  const double h = 1.0 / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i) {
      K[0][static_cast<std::size_t>(l.at(i, j, 0))] = (i == 0 || i == n) ? 2.0 : 1.0;  // K = A/h with A = h (unit depth)
      K[1][static_cast<std::size_t>(l.at(j, i, 0))] = (i == 0 || i == n) ? 2.0 : 1.0;
    }
  solver.commit();
  EXPECT_FALSE(solver.singular());
  std::vector<double> b(l.size, 0.0), x(l.size, 0.0);
  for_each_cell(l, [&](int i, int j, int, std::ptrdiff_t p) {
    const double xc = (i + 0.5) * h, yc = (j + 0.5) * h;
    b[static_cast<std::size_t>(p)] = 2 * pi * pi * std::sin(pi * xc) * std::sin(pi * yc) * h * h;
  });
  const auto rep = solver.solve(b, x);
  EXPECT_TRUE(rep.converged);
  *iterations = rep.iterations;
  double err = 0.0;
  for_each_cell(l, [&](int i, int j, int, std::ptrdiff_t p) {
    const double xc = (i + 0.5) * h, yc = (j + 0.5) * h;
    err = std::max(err, std::abs(x[static_cast<std::size_t>(p)] - std::sin(pi * xc) * std::sin(pi * yc)));
  });
  return err;
}

TEST(PressureSolver, DirichletPoissonConvergesAtSecondOrderInFewIterations) {
  int it32 = 0, it64 = 0, it128 = 0;
  const double e32 = dirichlet_error(32, &it32);
  const double e64 = dirichlet_error(64, &it64);
  const double e128 = dirichlet_error(128, &it128);
  // oracle: the analytic solution sin(pi x) sin(pi y); a second-order scheme quarters the error
  EXPECT_NEAR(std::log2(e32 / e64), 2.0, 0.2);
  EXPECT_NEAR(std::log2(e64 / e128), 2.0, 0.2);
  // multigrid-preconditioned CG: iteration count does not grow with the grid
  EXPECT_LE(it128, 20);
  EXPECT_LE(it128, it64 + 3);
}

// Periodic in x and y, no Dirichlet face: singular. -lap(phi) = f with
// phi = cos(2 pi x) cos(4 pi y), f = 20 pi^2 phi; the solution is defined up to a constant.
TEST(PressureSolver, PeriodicSingularSystemMatchesAnalyticSolutionUpToAConstant) {
  const int n = 64;
  const Layout l = Layout::make({n, n, 1}, 1);
  PressureSolver solver(l, {true, true, false}, MultigridSettings{.relative_tolerance = 1e-12});
  auto& K = solver.coefficients();
  for (auto& k : K[0]) k = 1.0;
  for (auto& k : K[1]) k = 1.0;
  solver.commit();
  EXPECT_TRUE(solver.singular());
  const double h = 1.0 / n;
  std::vector<double> b(l.size, 0.0), x(l.size, 0.0);
  auto exact = [](double xc, double yc) { return std::cos(2 * pi * xc) * std::cos(4 * pi * yc); };
  for_each_cell(l, [&](int i, int j, int, std::ptrdiff_t p) {
    b[static_cast<std::size_t>(p)] = 20 * pi * pi * exact((i + 0.5) * h, (j + 0.5) * h) * h * h;
  });
  const auto rep = solver.solve(b, x);
  EXPECT_TRUE(rep.converged);
  EXPECT_LE(rep.iterations, 25);
  double err = 0.0;
  for_each_cell(l, [&](int i, int j, int, std::ptrdiff_t p) {
    err = std::max(err, std::abs(x[static_cast<std::size_t>(p)] - exact((i + 0.5) * h, (j + 0.5) * h)));
  });
  EXPECT_LT(err, 5e-3);  // O(h^2) truncation: (20 pi^2 h^2 / 12) ~ 4e-3 relative
}

}  // namespace
}  // namespace kiln::fluid
