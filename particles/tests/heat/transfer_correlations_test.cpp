// Every transfer-correlation row builds from its example and has the lone-sphere limit (the
// correlations themselves: common/tests/correlations/heat_transfer_test.cpp).
#include <gtest/gtest.h>

#include "heat/transfer_correlation.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles {
namespace {

TEST(TransferRegistry, EveryRowBuildsFromItsExampleAndCitesItsSource) {
  for (const auto& row : transfer_correlations()) {
    const auto scene = SceneFile::parse(fmt::format("[t]\n{}\n", row.example));
    const auto model = select<TransferCorrelation>(transfer_correlations(), "t", scene.table("t"));
    ASSERT_NE(model, nullptr) << row.name;
    EXPECT_NEAR(model->number(0.0, 0.7, 1.0), 2.0, 1e-12) << row.name << ": Nu -> 2 for a lone sphere at rest";
    EXPECT_FALSE(row.reference.empty()) << row.name;
  }
}

}  // namespace
}  // namespace kiln::particles
