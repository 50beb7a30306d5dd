// The acceptance grid: 128 x 128, Re 100 and 400, within 2 % of the lid speed of
// Ghia, Ghia & Shin (1982) Table I. Labelled `slow` (minutes each on a busy machine).
#include <gtest/gtest.h>

#include "support/cavity.hpp"

namespace kiln::fluid {
namespace {

TEST(LidDrivenCavitySlow, Re100On128x128MatchesGhiaWithin2Percent) {
  EXPECT_LT(testing::cavity_ghia_error(128, 100, 2.0), 0.02);
}
TEST(LidDrivenCavitySlow, Re400On128x128MatchesGhiaWithin2Percent) {
  EXPECT_LT(testing::cavity_ghia_error(128, 400, 2.0), 0.02);
}

}  // namespace
}  // namespace kiln::fluid
