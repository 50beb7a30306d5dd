// Dry-air transport properties against Lemmon & Jacobsen (2004) via python3-iapws.
#include <gtest/gtest.h>

#include "kiln/properties/air.hpp"
#include "properties/reference_tables.inc"

namespace {

TEST(Air, ViscosityWithinOnePointFivePercentFrom273To600K) {
  for (const auto& row : lemmon_air_1atm)
    EXPECT_NEAR(kiln::air::viscosity(row.T_K) / row.viscosity_Pa_s, 1.0, 0.015) << row.T_K;
}

TEST(Air, ConductivityWithinOnePointFivePercentFrom273To600K) {
  for (const auto& row : lemmon_air_1atm)
    EXPECT_NEAR(kiln::air::conductivity(row.T_K) / row.conductivity_W_per_mK, 1.0, 0.015) << row.T_K;
}

TEST(Air, HeatCapacityWithinHalfPercent) {
  for (const auto& row : lemmon_air_1atm)
    EXPECT_NEAR(kiln::air::heat_capacity(row.T_K) / row.cp_J_per_kgK, 1.0, 0.005) << row.T_K;
}

}  // namespace
