// [fluid.prescribed.drag]: every row gives Gidaspow's (1994) per-volume beta as printed (eq. 5.67
// Ergun, eq. 5.68 Wen-Yu), which is n beta_i of the particles' [drag] law of the same name
// (kiln/correlations/drag.hpp), and nothing where there is no bed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kiln/scene/scene_file.hpp"
#include "sources/drag_model.hpp"

namespace kiln::fluid {
namespace {

constexpr double rho = 1.2, mu = 1.8e-5, d = 3e-3;

std::unique_ptr<BedDrag> bed(const std::string& model) {
  const auto scene = SceneFile::parse("[drag]\nmodel = \"" + model + "\"\nparticle_diameter_m = 0.003\n");
  return select<BedDrag>(bed_drag_models(), "bed drag", scene.table("drag"));
}

double ergun_as_printed(double eps, double u) {
  return 150 * (1 - eps) * (1 - eps) * mu / (eps * d * d) + 1.75 * (1 - eps) * rho * u / d;
}
double wen_yu_as_printed(double eps, double u) {
  const double re = eps * rho * u * d / mu;
  const double cd = re < 1000 ? 24 / re * (1 + 0.15 * std::pow(re, 0.687)) : 0.44;
  return 0.75 * cd * eps * (1 - eps) * rho * u / d * std::pow(eps, -2.65);
}

TEST(BedDrag, RowsAreGidaspowsPerVolumeForms) {
  const auto ergun = bed("ergun"), wen_yu = bed("wen_yu"), gidaspow = bed("gidaspow");
  for (double eps : {0.4, 0.7, 0.85, 0.95})
    for (double u : {1e-3, 0.5, 5.0, 110.0}) {
      EXPECT_NEAR(ergun->beta(eps, mu, rho, u) / ergun_as_printed(eps, u), 1.0, 1e-13) << eps << " " << u;
      EXPECT_NEAR(wen_yu->beta(eps, mu, rho, u) / wen_yu_as_printed(eps, u), 1.0, 1e-13) << eps << " " << u;
      const double expected = eps < 0.8 ? ergun_as_printed(eps, u) : wen_yu_as_printed(eps, u);
      EXPECT_NEAR(gidaspow->beta(eps, mu, rho, u) / expected, 1.0, 1e-13) << eps << " " << u;
    }
  // Gas at rest: Wen-Yu's Stokes limit 18 mu (1 - eps) eps^-2.65 / d^2, finite.
  EXPECT_NEAR(wen_yu->beta(0.9, mu, rho, 0.0) / (18 * mu * 0.1 * std::pow(0.9, -2.65) / (d * d)), 1.0, 1e-13);
}

TEST(BedDrag, NoBedNoDrag) {
  for (const auto& row : bed_drag_models()) {
    const auto law = bed(std::string(row.name));
    EXPECT_EQ(law->beta(1.0, mu, rho, 1.0), 0.0) << row.name;
    EXPECT_GT(law->beta(0.5, mu, rho, 1.0), 0.0) << row.name;
  }
}

}  // namespace
}  // namespace kiln::fluid
