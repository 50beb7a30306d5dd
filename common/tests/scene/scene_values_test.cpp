// What a scene value is checked against, whichever reader reads it: finiteness, the shared range of
// its quantity, the humidity of a gas, the text of the file itself.
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/properties/humid_air.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/scene/humidity.hpp"
#include "kiln/scene/quantities.hpp"
#include "kiln/scene/scene_file.hpp"
#include "kiln/scene/vectors.hpp"

namespace {

using kiln::Range;
using kiln::SceneError;
using kiln::SceneFile;

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

kiln::Params table_of(const std::string& text) {
  static std::vector<SceneFile> kept;  // the Params view needs its scene alive
  kept.push_back(SceneFile::parse("[t]\n" + text, "v.toml"));
  return kept.back().table("t");
}

// Range::positive() let inf through (issue 13, item 3: end_time_s = inf ran with
// -9223372036854775808 windows); no range lets inf or nan through now.
TEST(SceneValues, NoRangeAcceptsInfOrNan) {
  for (const Range r : {Range::any(), Range::positive(), Range::non_negative(), Range::at_least(1.0), Range::above(0.0)}) {
    EXPECT_FALSE(r.contains(std::numeric_limits<double>::infinity())) << r.describe();
    EXPECT_FALSE(r.contains(-std::numeric_limits<double>::infinity())) << r.describe();
    EXPECT_FALSE(r.contains(std::nan(""))) << r.describe();
    EXPECT_TRUE(r.contains(1e300) || r.lo > 0 || r.hi < 1e300) << r.describe();
  }
  const auto t = table_of("end_time_s = inf\nwindow_s = nan\n");
  const std::string m = message_of([&] { (void)t.number("end_time_s", Range::positive()); });
  EXPECT_NE(m.find("v.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("inf is not a finite number"), std::string::npos) << m;
  EXPECT_NE(message_of([&] { (void)t.number("window_s"); }).find("nan is not a finite number"), std::string::npos);
}

TEST(SceneValues, ArrayElementsAreFiniteToo) {
  const auto t = table_of("g = [0, 0, -inf]\n");
  const std::string m = message_of([&] { (void)t.numbers("g", Range::any(), 3); });
  EXPECT_NE(m.find("array element 2: -inf is not a finite number"), std::string::npos) << m;
}

// Relative humidity 1 at 473 K in [fluid.initial] became pure steam (Y = 1): p_sat(473 K) is
// 1.55 MPa (IAPWS), 15 times the gas pressure; refused with the numbers.
TEST(SceneValues, RelativeHumidityWhoseVapourPressureExceedsThePressureIsRefused) {
  const auto t = table_of("relative_humidity = 1.0\n");
  const std::string m = message_of([&] { (void)kiln::read_vapour_mass_fraction(t, 473.0, 101325.0, 0.0); });
  EXPECT_NE(m.find("relative_humidity = 1 at 473 K"), std::string::npos) << m;
  EXPECT_NE(m.find("1550 kPa"), std::string::npos) << m;  // p_sat(473 K) = 1.5537 MPa (IAPWS-95)
  EXPECT_NE(m.find("101.3 kPa"), std::string::npos) << m;
  // Below the boiling point every relative humidity fits: Y follows p_v = RH p_sat.
  const double y = kiln::read_vapour_mass_fraction(t, 353.15, 101325.0, 0.0);
  EXPECT_NEAR(kiln::humid_air::vapour_partial_pressure(101325.0, y), kiln::water::saturation_pressure(353.15), 1e-6);
}

TEST(SceneValues, RelativeHumidityAboveOneAndBothHumidityKeysAreRefused) {
  EXPECT_NE(message_of([&] { (void)kiln::read_vapour_mass_fraction(table_of("relative_humidity = 2\n"), 300, 1e5, 0); })
                .find("[0, 1]"),
            std::string::npos);
  const std::string both = message_of([&] {
    (void)kiln::read_vapour_mass_fraction(table_of("relative_humidity = 0.5\nvapour_mass_fraction = 0.01\n"), 300, 1e5, 0);
  });
  EXPECT_NE(both.find("alternatives: give one, not both"), std::string::npos) << both;
  EXPECT_DOUBLE_EQ(kiln::read_vapour_mass_fraction(table_of("x = 1\n"), 300, 1e5, 0.25), 0.25);
}

TEST(SceneValues, VelocitiesAreBoundedByTheirSpeed) {
  const auto t = table_of("u = [1e308, 1e308, 0]\nv = [600, 0, 800]\nw = [0, 0, 0]\n");
  EXPECT_NE(message_of([&] { (void)kiln::read_velocity(t, "u"); }).find("a speed of 1.41421e+308 m/s is out of range"), std::string::npos);
  EXPECT_EQ(kiln::read_velocity(t, "v")[2], 800.0);  // |v| = 1000 m/s, the limit
  EXPECT_NE(message_of([&] { (void)kiln::read_direction(t, "w"); }).find("must not be zero"), std::string::npos);
}

TEST(SceneValues, TheSceneFileMustBeUtf8Text) {
  EXPECT_NE(message_of([] { (void)SceneFile::parse("\xFF\xFE[\0r\0", "u.toml"); }).find("UTF-16"), std::string::npos);
  const std::string latin1 = message_of([] { (void)SceneFile::parse("# ok\n# temp\xE9rature\n[run]\n", "l.toml"); });
  EXPECT_NE(latin1.find("l.toml:2"), std::string::npos) << latin1;
  EXPECT_NE(latin1.find("0xE9"), std::string::npos) << latin1;
  EXPECT_NE(message_of([] { (void)SceneFile::parse(std::string("[run]\n\0", 7), "n.toml"); }).find("NUL"), std::string::npos);
  EXPECT_NO_THROW((void)SceneFile::parse("# temp\xC3\xA9rature: UTF-8 is fine\n[run]\n", "ok.toml"));
}

// [heat_transfr] was blamed on [drying] model (the table it was meant to be was missing).
TEST(SceneValues, AMisspeltTableIsNamedBeforeAnythingIsRead) {
  const auto scene = SceneFile::parse("[run]\nmode = \"dem\"\n[heat_transfr]\nmodel = \"gunn\"\n", "m.toml");
  const std::string m = message_of([&] { scene.check_tables(); });
  EXPECT_NE(m.find("m.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean [heat_transfer]?"), std::string::npos) << m;
  EXPECT_NO_THROW(SceneFile::parse("[run]\n[fluid.grid]\n[[walls]]\n", "ok.toml").check_tables());
}

}  // namespace
