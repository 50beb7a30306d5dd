// Lid-driven cavity against Ghia, Ghia & Shin (1982), J. Comput. Phys. 48, 387, Table I
// (equations/ghia_1982_table1.txt): u on the vertical centreline at the 15 interior points.
// Coarse variants, always run: 64 x 64 within 3 % of the lid speed (the 128 x 128 acceptance
// runs with 2 % are in cavity_slow_test.cpp, label slow).
#include <gtest/gtest.h>

#include "support/cavity.hpp"

namespace kiln::fluid {
namespace {

TEST(LidDrivenCavity, Re100On64x64MatchesGhiaWithin3Percent) { EXPECT_LT(testing::cavity_ghia_error(64, 100, 4.0), 0.03); }
TEST(LidDrivenCavity, Re400On64x64MatchesGhiaWithin3Percent) { EXPECT_LT(testing::cavity_ghia_error(64, 400, 4.0), 0.03); }

}  // namespace
}  // namespace kiln::fluid
