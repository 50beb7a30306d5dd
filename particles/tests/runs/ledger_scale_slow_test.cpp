// Issue 13, item 4 at ten million beads (label slow: about a minute and 4 GB; ledger_scale_test.cpp
// runs a million in the default suite).
#include <gtest/gtest.h>

#include "support/equal_beads_books.hpp"

namespace kiln::particles {
namespace {

TEST(LedgerScaleSlow, TenMillionBeadsCloseInWindowsOfOneSecondAndOfOneNanosecond) {
  testing::expect_round_off_only(testing::books_of_equal_beads(10'000'000, 3, 1.0), "1e7 beads, 3 windows of 1 s");
  testing::expect_round_off_only(testing::books_of_equal_beads(10'000'000, 3, 1e-9), "1e7 beads, 3 windows of 1e-9 s");
}

}  // namespace
}  // namespace kiln::particles
