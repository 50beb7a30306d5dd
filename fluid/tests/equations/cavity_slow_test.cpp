// The acceptance grid: 128 x 128, Re 100 and 400, within 2 % of the lid speed of
// Ghia, Ghia & Shin (1982) Table I. Labelled `slow` (a minute or more each on a busy machine).
#include <gtest/gtest.h>

namespace kiln::fluid {
double cavity_error(int n, int re);  // cavity_test.cpp
namespace {

TEST(LidDrivenCavitySlow, Re100On128x128MatchesGhiaWithin2Percent) { EXPECT_LT(cavity_error(128, 100), 0.02); }
TEST(LidDrivenCavitySlow, Re400On128x128MatchesGhiaWithin2Percent) { EXPECT_LT(cavity_error(128, 400), 0.02); }

}  // namespace
}  // namespace kiln::fluid
