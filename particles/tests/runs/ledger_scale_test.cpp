// Issue 13, item 4: the books raised false alarms at scale. With 1e6 equal beads, 3 windows of 1 s
// gave "water leaks ... relative residual 1.98e-09 > 1e-09" (a plain sum of a million equal
// numbers drifts by up to a million roundings, and the water lost is a difference of two such
// sums), and windows of 1e-9 s gave "energy leaks ... 2.71e-08" (such a window moves less energy
// than the last bits of what the particles hold). Now every total is a compensated sum and the
// residual refers to what the books hold and move: a correct run closes near 1e-15 at any count
// (1e7 beads: ledger_scale_slow_test.cpp, label slow).
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/numerics/compensated_sum.hpp"
#include "support/equal_beads_books.hpp"

namespace kiln::particles {
namespace {

// Neumaier's sum of n equal terms is the correctly rounded n x (within an ulp); a plain sum of the
// same terms is off by many.
TEST(CompensatedSum, TenMillionEqualTermsAddUpToTheirProductWithinAnUlp) {
  const double x = 0.1, n = 1e7;
  CompensatedSum s;
  double plain = 0;
  for (int k = 0; k < 10'000'000; ++k) {
    s += x;
    plain += x;
  }
  const double ulp = std::nextafter(n * x, 2 * n * x) - n * x;
  EXPECT_LE(std::abs(s.value() - n * x), ulp);
  EXPECT_GT(std::abs(plain - n * x), 1000 * ulp) << "a plain sum of these drifts (the reason for the compensation)";
  CompensatedSum continued(s.value_part(), s.compensation());
  EXPECT_EQ(continued.value(), s.value()) << "what a restart file keeps continues the sum exactly";
}

TEST(LedgerScale, AMillionBeadsCloseInWindowsOfOneSecondAndOfOneNanosecond) {
  testing::expect_round_off_only(testing::books_of_equal_beads(1'000'000, 3, 1.0), "1e6 beads, 3 windows of 1 s");
  testing::expect_round_off_only(testing::books_of_equal_beads(1'000'000, 3, 1e-9), "1e6 beads, 3 windows of 1e-9 s");
}

}  // namespace
}  // namespace kiln::particles
