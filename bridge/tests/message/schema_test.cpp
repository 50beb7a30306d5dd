#include <gtest/gtest.h>

#include "kiln/bridge/error.hpp"
#include "message/schema.hpp"

namespace kiln::bridge::wire {
namespace {

const FieldOffer particles_with_drying{
    catalogue_fields({"solid_volume_fraction", "heat_source", "vapour_source", "vapour_enthalpy_source"}),
    catalogue_reads({"gas_velocity", "gas_temperature", "vapour_mass_fraction"})};
const FieldOffer particles_without_drying{catalogue_fields({"solid_volume_fraction", "heat_source"}),
                                          catalogue_reads({"gas_velocity", "gas_temperature"})};
// A fluid that writes every gas field and reads vapour sources only if someone writes them.
const FieldOffer fluid = [] {
  FieldOffer f{catalogue_fields({"gas_velocity", "gas_pressure_gradient", "gas_temperature", "vapour_mass_fraction",
                                 "gas_density", "gas_viscosity", "gas_pressure"}),
               catalogue_reads({"solid_volume_fraction", "heat_source"})};
  for (auto& r : catalogue_reads({"vapour_source", "vapour_enthalpy_source"}, Need::optional)) f.reads.push_back(r);
  return f;
}();

std::vector<std::string> names(const std::vector<FieldSpec>& v) {
  std::vector<std::string> n;
  for (const auto& f : v) n.push_back(f.name);
  return n;
}

TEST(Schema, ExchangesExactlyWhatTheReadersAskFor) {
  const auto with = negotiate({particles_with_drying, fluid}, Scheme::serial, 1, {});
  EXPECT_EQ(names(with.fluid_writes), (std::vector<std::string>{"gas_velocity", "gas_temperature", "vapour_mass_fraction"}));
  EXPECT_EQ(names(with.controller_writes),
            (std::vector<std::string>{"solid_volume_fraction", "heat_source", "vapour_source", "vapour_enthalpy_source"}));
  // No drying: no vapour field in either direction.
  const auto without = negotiate({particles_without_drying, fluid}, Scheme::serial, 1, {});
  EXPECT_EQ(names(without.fluid_writes), (std::vector<std::string>{"gas_velocity", "gas_temperature"}));
  EXPECT_EQ(names(without.controller_writes), (std::vector<std::string>{"solid_volume_fraction", "heat_source"}));
}

TEST(Schema, RequiredFieldNobodyWritesIsNamed) {
  FieldOffer needy = fluid;
  needy.reads.push_back({catalogue_field("drag_coefficient"), Need::required});
  try {
    (void)negotiate({particles_without_drying, needy, "the controller", "the fluid 'toy'"}, Scheme::serial, 1, {});
    FAIL() << "negotiated a schema with a required field nobody writes";
  } catch (const BridgeError& e) {
    EXPECT_EQ(e.code(), ErrorCode::missing_field);
    EXPECT_NE(e.cause().find("drag_coefficient"), std::string::npos) << e.cause();
    EXPECT_NE(e.cause().find("the fluid 'toy'"), std::string::npos) << e.cause();
  }
}

TEST(Schema, DisagreeingComponentsOrUnitsAreAMismatch) {
  FieldOffer odd = particles_without_drying;
  odd.reads[1].field.unit = "degC";
  try {
    (void)negotiate({odd, fluid}, Scheme::serial, 1, {});
    FAIL();
  } catch (const BridgeError& e) {
    EXPECT_EQ(e.code(), ErrorCode::schema_mismatch);
  }
  // units are compared byte for byte, and the message says how the catalogue spells them
  FieldOffer caret = fluid;
  caret.writes[4].unit = "kg/m^3";  // gas_density
  FieldOffer dense = particles_without_drying;
  dense.reads.push_back({catalogue_field("gas_density"), Need::required});
  try {
    (void)negotiate({dense, caret}, Scheme::serial, 1, {});
    FAIL();
  } catch (const BridgeError& e) {
    EXPECT_EQ(e.code(), ErrorCode::schema_mismatch);
    EXPECT_NE(e.cause().find("kg/m^3"), std::string::npos) << e.cause();
    EXPECT_NE(e.cause().find("byte for byte"), std::string::npos) << e.cause();
  }
  FieldOffer twice = fluid;
  twice.writes.push_back(catalogue_field("gas_velocity"));
  EXPECT_THROW(check_offer(twice, "the fluid"), BridgeError);
}

TEST(Catalogue, UnknownNamesListTheValidOnes) {
  EXPECT_EQ(catalogue_field("gas_velocity").components, 3);
  EXPECT_EQ(catalogue_field("drag_coefficient").unit, "kg/(m3 s)");
  try {
    (void)catalogue_field("gas_speed");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gas_velocity"), std::string::npos);
  }
}

}  // namespace
}  // namespace kiln::bridge::wire
