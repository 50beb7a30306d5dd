// Nusselt/Sherwood correlations of kiln/correlations/heat_transfer.hpp against their published
// equations and limits.
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/correlations/heat_transfer.hpp"

namespace kiln::heat_transfer {
namespace {

TEST(RanzMarshall, ConductionLimitAndPublishedForm) {
  EXPECT_DOUBLE_EQ(ranz_marshall_number(0.0, 0.71), 2.0);  // Li-Mason eq. 8: stagnant sphere
  // Ranz & Marshall 1952: Nu = 2 + 0.6 Re^1/2 Pr^1/3; Re = 100, Pr = 0.71: 2 + 6 * 0.8921 = 7.3527
  EXPECT_NEAR(ranz_marshall_number(100.0, 0.71), 2.0 + 6.0 * 0.892112, 1e-5);
}

TEST(LiMason, ThreeBranchesOfEquations12To14) {
  const double pr = 0.71, eps = 0.9, n = 3.5, f = std::pow(0.9, 3.5), pr13 = std::cbrt(0.71);
  EXPECT_NEAR(li_mason_number(100, pr, eps, n), 2 + 0.6 * f * 10 * pr13, 1e-12);                               // eq. 12
  EXPECT_NEAR(li_mason_number(900, pr, eps, n), 2 + 0.5 * f * 30 * pr13 + 0.02 * f * std::pow(900, 0.8) * pr13, 1e-12);  // eq. 13
  EXPECT_NEAR(li_mason_number(4000, pr, eps, n), 2 + 4.5e-5 * f * std::pow(4000, 1.8), 1e-9);                  // eq. 14
  // With eps = 1 and Re <= 200 it is Ranz-Marshall (eq. 12 reduces to eq. 9).
  EXPECT_DOUBLE_EQ(li_mason_number(150, pr, 1.0, n), ranz_marshall_number(150, pr));
}

TEST(LiMason, BranchesNearlyMeetAtTheirLimits) {
  // The published branches are not exactly continuous; at Re = 200 and 1500 they differ by < 2 % (Pr 0.71).
  for (double re : {200.0, 1500.0}) {
    const double below = li_mason_number(re * (1 - 1e-9), 0.71, 1.0, 3.5);
    const double above = li_mason_number(re * (1 + 1e-9), 0.71, 1.0, 3.5);
    EXPECT_NEAR(above / below, 1.0, 0.02) << re;
  }
}

TEST(Gunn, SingleSphereLimitAndBedValue) {
  EXPECT_NEAR(gunn_number(0.0, 0.71, 1.0), 2.0, 1e-12);  // (7 - 10 + 5) = 2 at eps = 1
  // Gunn 1978 eq. 21 at eps = 0.4, Re_s = 0.4 * 250 = 100, Pr = 0.71:
  // (7 - 4 + 0.8)(1 + 0.7 * 100^0.2 * 0.8921) + (1.33 - 0.96 + 0.192) * 100^0.7 * 0.8921
  const double expected = 3.8 * (1 + 0.7 * std::pow(100.0, 0.2) * 0.892112) + 0.562 * std::pow(100.0, 0.7) * 0.892112;
  EXPECT_NEAR(gunn_number(250.0, 0.71, 0.4), expected, 1e-4);
}

}  // namespace
}  // namespace kiln::heat_transfer
