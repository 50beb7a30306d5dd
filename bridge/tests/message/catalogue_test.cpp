// The field catalogue (kiln/bridge/fields.hpp): ids, views, field uses and value ranges. Its copies
// in PROTOCOL.md and the Python client are checked by check_catalogue_tables.py (bridge.catalogue.copies).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "kiln/bridge/fields.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::bridge {
namespace {

TEST(Catalogue, IdsAndNamesAreOneAnother) {
  for (const auto& e : catalogue()) {
    EXPECT_EQ(find_field(e.name), e.id);
    EXPECT_EQ(name_of(e.id), e.name);
    EXPECT_EQ(catalogue_field(e.id), catalogue_field(e.name));
  }
  EXPECT_EQ(find_field("heat_sauce"), std::nullopt);
  EXPECT_EQ(catalogue(Direction::fluid_to_particles).size() + catalogue(Direction::particles_to_fluid).size(),
            catalogue().size());
  for (const auto& e : catalogue(Direction::particles_to_fluid)) EXPECT_EQ(e.direction, Direction::particles_to_fluid);
}

TEST(Catalogue, FieldViewsHoldTheFieldsOfOneDirection) {
  GasViews gas;
  const std::vector<double> T{300.0, 310.0};
  gas[FieldId::gas_temperature] = T;
  EXPECT_EQ(gas.gas_temperature().data(), T.data());
  EXPECT_EQ(gas.field("gas_temperature").size(), 2u);
  EXPECT_TRUE(gas.field("heat_source").empty());  // a source: not a gas field
  EXPECT_TRUE(gas.field("nonsense").empty());
  EXPECT_THROW((void)gas[FieldId::heat_source], std::out_of_range);
  EXPECT_EQ(SourceViews::ids().front(), FieldId::solid_volume_fraction);
  EXPECT_EQ(SourceViews::ids().size(), catalogue(Direction::particles_to_fluid).size());
}

// Models declare their fields; a side adds them up in its models' order, each field once, and a
// read that one model requires is required even where another takes it as optional.
TEST(Catalogue, FieldUsesAddUpInOrderEachFieldOnce) {
  using enum FieldId;
  FieldUse use{.writes = {heat_source}, .reads = {{gas_velocity}, {gas_pressure, Need::optional}}};
  use += {.writes = {vapour_source, heat_source}, .reads = {{gas_temperature}, {gas_pressure}, {gas_velocity}}};
  EXPECT_EQ(use.writes, (std::vector<FieldId>{heat_source, vapour_source}));
  EXPECT_EQ(use.reads, (std::vector<FieldUse::Read>{{gas_velocity}, {gas_pressure, Need::required}, {gas_temperature}}));
  const auto offer = field_offer(use);
  ASSERT_EQ(offer.writes.size(), 2u);
  EXPECT_EQ(offer.writes[1], catalogue_field("vapour_source"));
  EXPECT_EQ(offer.reads[1].field.name, "gas_pressure");
}

TEST(Catalogue, RangesRefuseWhatNoGasIsAndNameTheFirstBadValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto T = value_range("gas_temperature");
  for (double bad : {nan, inf, -50.0, 0.0, 1e5}) EXPECT_FALSE(T.contains(bad)) << bad;
  for (double ok : {50.0, 293.15, 2000.0, 1e4}) EXPECT_TRUE(T.contains(ok)) << ok;
  const auto Y = value_range("vapour_mass_fraction");
  EXPECT_FALSE(Y.contains(1.5));
  EXPECT_FALSE(Y.contains(-1e-300));
  EXPECT_TRUE(Y.contains(1.0));
  EXPECT_FALSE(value_range("gas_pressure").contains(-1.0));
  EXPECT_FALSE(value_range("gas_pressure").contains(0.0));
  EXPECT_FALSE(value_range("gas_velocity").contains(1e200));
  EXPECT_FALSE(value_range("solid_volume_fraction").contains(1.0));
  EXPECT_TRUE(value_range("heat_source").contains(-1e300));
  EXPECT_FALSE(value_range("heat_source").contains(inf));
  EXPECT_FALSE(value_range("a_field_of_my_own").contains(nan));  // not in the catalogue: finite
  const std::vector<double> v{300.0, 301.0, nan, 1e5};
  EXPECT_EQ(first_value_outside(v, T), 2u);
  EXPECT_EQ(first_value_outside(std::span(v).first(2), T), std::nullopt);
  EXPECT_EQ(T.describe("K"), "finite and in [50, 10000] K");
  EXPECT_EQ(value_range("drag_coefficient").describe("kg/(m3 s)"), "finite and >= 0 kg/(m3 s)");
}

}  // namespace
}  // namespace kiln::bridge
