#include "support/cavity.hpp"

#include "support/cases.hpp"

namespace kiln::fluid::testing {

double cavity_ghia_error(int n, int re, double courant) {
  const auto rows = ghia_table();
  if (rows.size() != 17u) throw std::runtime_error("equations/ghia_1982_table1.txt: expected 17 rows");
  FluidSolver s(SceneFile::parse(cavity_scene(n, re, courant)));
  run_to_steady(s, 1.0, 1e-5, 200.0);
  std::vector<double> ys;
  for (const auto& r : rows)
    if (r.y > 0.0 && r.y < 1.0) ys.push_back(r.y);
  const auto u = centreline_u(s, ys);
  double worst = 0.0;
  std::size_t i = 0;
  for (const auto& r : rows) {
    if (!(r.y > 0.0 && r.y < 1.0)) continue;
    const double ref = re == 100 ? r.re100 : re == 400 ? r.re400 : r.re1000;
    worst = std::max(worst, std::abs(u[i++] - ref));
  }
  std::printf("cavity %d x %d, Re %d: steady at t = %.0f, max |u - u_Ghia| = %.5f\n", n, n, re, s.time(), worst);
  return worst;
}

}  // namespace kiln::fluid::testing
