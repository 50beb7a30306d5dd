// Scene-file reading: values, types, ranges (finite, shared per quantity), humidity, the file's
// text, and the file:line of every complaint.
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/properties/humid_air.hpp"
#include "kiln/testing/error_of.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/humidity.hpp"
#include "kiln/scene/quantities.hpp"
#include "kiln/scene/scene_file.hpp"
#include "kiln/scene/vectors.hpp"

namespace {

using kiln::Range;
using kiln::SceneError;
using kiln::SceneFile;

const char* kScene = R"(# test scene
[gas]
temperature_K = 413.15
pressure_Pa = 101325
relative_humidity = 0.1

[drying]
model = "receding_core"
crust_porosity = 1.4

[[gas.schedule]]
time_s = 0
temperature_K = 300
)";

using kiln::testing::error_of;

TEST(Params, ReadsNumbersAndAcceptsIntegersAsFloats) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const auto gas = scene.table("gas");
  EXPECT_DOUBLE_EQ(gas.number("temperature_K", Range::positive()), 413.15);
  EXPECT_DOUBLE_EQ(gas.number("pressure_Pa"), 101325.0);
  EXPECT_DOUBLE_EQ(gas.number_or("velocity_m_per_s", 2.5), 2.5);
}

TEST(Params, OutOfRangeNamesFileLineKeyAndRange) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const std::string m = error_of([&] { (void)scene.table("drying").number("crust_porosity", Range::open(0, 1)); });
  EXPECT_NE(m.find("a.toml:9"), std::string::npos) << m;
  EXPECT_NE(m.find("[drying] crust_porosity"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 1)"), std::string::npos) << m;
}

TEST(Params, WrongTypeIsReported) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const std::string m = error_of([&] { (void)scene.table("drying").number("model"); });
  EXPECT_NE(m.find("a.toml:8"), std::string::npos) << m;
  EXPECT_NE(m.find("got a string"), std::string::npos) << m;
}

TEST(Params, MissingKeyPointsAtTheTable) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const std::string m = error_of([&] { (void)scene.table("gas").number("velocity_m_per_s"); });
  EXPECT_NE(m.find("a.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
}

TEST(Params, UnreadKeySuggestsTheClosestKnownKey) {
  const auto scene = SceneFile::parse("[gas]\ntemperature_K = 300\ntemprature_K = 310\n", "b.toml");
  (void)scene.table("gas").number("temperature_K");
  const std::string m = error_of([&] { scene.check_unread(); });
  EXPECT_NE(m.find("b.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'temperature_K'"), std::string::npos) << m;
}

TEST(Params, UnknownTopLevelTableIsRejected) {
  const auto scene = SceneFile::parse("[gass]\nx = 1\n", "c.toml");
  (void)scene.has("gas");
  const std::string m = error_of([&] { scene.check_unread(); });
  EXPECT_NE(m.find("unknown table"), std::string::npos) << m;
  EXPECT_NE(m.find("'gas'"), std::string::npos) << m;
}

TEST(Params, TablesOwnedByTheOtherProcessAreSkipped) {
  const auto scene = SceneFile::parse("[fluid]\nanything = 1\n", "d.toml");
  EXPECT_NO_THROW(scene.check_unread({"fluid"}));
}

TEST(Params, KeysReadElsewhereAreKnownButOthersStillRefused) {
  const auto scene = SceneFile::parse("[run]\nmode = \"coupled\"\nwindow_s = 1\nwindow = 2\n", "e.toml");
  scene.table("run").read_elsewhere({"mode", "window_s"});
  const std::string m = error_of([&] { scene.check_unread(); });
  EXPECT_NE(m.find("e.toml:4"), std::string::npos) << m;  // window, not mode or window_s
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
}

TEST(Params, ArrayOfTablesHasIndexedPaths) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const auto rows = scene.table("gas").tables("schedule");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].path(), "gas.schedule[0]");
  EXPECT_DOUBLE_EQ(rows[0].number("temperature_K"), 300.0);
}

TEST(Params, SyntaxErrorHasLine) {
  const std::string m = error_of([] { (void)SceneFile::parse("[gas]\ntemperature_K = = 3\n", "e.toml"); });
  EXPECT_NE(m.find("e.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST(Params, ChoiceListsAlternatives) {
  const auto scene = SceneFile::parse("[drag]\nmodel = \"shiller_naumann\"\n", "f.toml");
  const std::string m =
      error_of([&] { (void)scene.table("drag").choice("model", {"schiller_naumann", "gidaspow"}); });
  EXPECT_NE(m.find("did you mean 'schiller_naumann'"), std::string::npos) << m;
  EXPECT_NE(m.find("gidaspow"), std::string::npos) << m;
}

struct Toy {
  virtual ~Toy() = default;
  virtual double value() const = 0;
};
struct ToyA : Toy {
  explicit ToyA(const kiln::Params& p) : v(p.number_or("coefficient", 1.0)) {}
  double value() const override { return v; }
  double v;
};
constexpr kiln::ModelEntry<Toy> toys[] = {
    {"toy_a", "none", "coefficient [-] (1)", "model = \"toy_a\"", kiln::make<ToyA, Toy>},
};

TEST(Registry, SelectBuildsAndRejectsMisspeltCoefficients) {
  const auto good = SceneFile::parse("[toy]\nmodel = \"toy_a\"\ncoefficient = 3\n");
  EXPECT_DOUBLE_EQ(kiln::select<Toy>(toys, "toy", good.table("toy"))->value(), 3.0);
  const auto bad = SceneFile::parse("[toy]\nmodel = \"toy_a\"\ncoeficient = 3\n", "g.toml");
  const std::string m = error_of([&] { (void)kiln::select<Toy>(toys, "toy", bad.table("toy")); });
  EXPECT_NE(m.find("g.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'coefficient'"), std::string::npos) << m;
}

// What a scene value is checked against, whichever reader reads it: finiteness, the shared range of
// its quantity, the humidity of a gas, the text of the file itself.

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
  const std::string m = error_of([&] { (void)t.number("end_time_s", Range::positive()); });
  EXPECT_NE(m.find("v.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("inf is not a finite number"), std::string::npos) << m;
  EXPECT_NE(error_of([&] { (void)t.number("window_s"); }).find("nan is not a finite number"), std::string::npos);
}

TEST(SceneValues, ArrayElementsAreFiniteToo) {
  const auto t = table_of("g = [0, 0, -inf]\n");
  const std::string m = error_of([&] { (void)t.numbers("g", Range::any(), 3); });
  EXPECT_NE(m.find("array element 2: -inf is not a finite number"), std::string::npos) << m;
}

// Relative humidity 1 at 473 K in [fluid.initial] became pure steam (Y = 1): p_sat(473 K) is
// 1.55 MPa (IAPWS), 15 times the gas pressure; refused with the numbers.
TEST(SceneValues, RelativeHumidityWhoseVapourPressureExceedsThePressureIsRefused) {
  const auto t = table_of("relative_humidity = 1.0\n");
  const std::string m = error_of([&] { (void)kiln::read_vapour_mass_fraction(t, 473.0, 101325.0, 0.0); });
  EXPECT_NE(m.find("relative_humidity = 1 at 473 K"), std::string::npos) << m;
  EXPECT_NE(m.find("1550 kPa"), std::string::npos) << m;  // p_sat(473 K) = 1.5537 MPa (IAPWS-95)
  EXPECT_NE(m.find("101.3 kPa"), std::string::npos) << m;
  // Below the boiling point every relative humidity fits: Y follows p_v = RH p_sat.
  const double y = kiln::read_vapour_mass_fraction(t, 353.15, 101325.0, 0.0);
  EXPECT_NEAR(kiln::humid_air::vapour_partial_pressure(101325.0, y), kiln::water::saturation_pressure(353.15), 1e-6);
}

TEST(SceneValues, RelativeHumidityAboveOneAndBothHumidityKeysAreRefused) {
  EXPECT_NE(error_of([&] { (void)kiln::read_vapour_mass_fraction(table_of("relative_humidity = 2\n"), 300, 1e5, 0); })
                .find("[0, 1]"),
            std::string::npos);
  const std::string both = error_of([&] {
    (void)kiln::read_vapour_mass_fraction(table_of("relative_humidity = 0.5\nvapour_mass_fraction = 0.01\n"), 300, 1e5, 0);
  });
  EXPECT_NE(both.find("alternatives: give one, not both"), std::string::npos) << both;
  EXPECT_DOUBLE_EQ(kiln::read_vapour_mass_fraction(table_of("x = 1\n"), 300, 1e5, 0.25), 0.25);
}

TEST(SceneValues, VelocitiesAreBoundedByTheirSpeed) {
  const auto t = table_of("u = [1e308, 1e308, 0]\nv = [600, 0, 800]\nw = [0, 0, 0]\n");
  EXPECT_NE(error_of([&] { (void)kiln::read_velocity(t, "u"); }).find("a speed of 1.41421e+308 m/s is out of range"), std::string::npos);
  EXPECT_EQ(kiln::read_velocity(t, "v")[2], 800.0);  // |v| = 1000 m/s, the limit
  EXPECT_NE(error_of([&] { (void)kiln::read_direction(t, "w"); }).find("must not be zero"), std::string::npos);
}

TEST(SceneValues, TheSceneFileMustBeUtf8Text) {
  EXPECT_NE(error_of([] { (void)SceneFile::parse("\xFF\xFE[\0r\0", "u.toml"); }).find("UTF-16"), std::string::npos);
  const std::string latin1 = error_of([] { (void)SceneFile::parse("# ok\n# temp\xE9rature\n[run]\n", "l.toml"); });
  EXPECT_NE(latin1.find("l.toml:2"), std::string::npos) << latin1;
  EXPECT_NE(latin1.find("0xE9"), std::string::npos) << latin1;
  EXPECT_NE(error_of([] { (void)SceneFile::parse(std::string("[run]\n\0", 7), "n.toml"); }).find("NUL"), std::string::npos);
  EXPECT_NO_THROW((void)SceneFile::parse("# temp\xC3\xA9rature: UTF-8 is fine\n[run]\n", "ok.toml"));
}

// [heat_transfr] was blamed on [drying] model (the table it was meant to be was missing).
TEST(SceneValues, AMisspeltTableIsNamedBeforeAnythingIsRead) {
  const auto scene = SceneFile::parse("[run]\nmode = \"dem\"\n[heat_transfr]\nmodel = \"gunn\"\n", "m.toml");
  const std::string m = error_of([&] { scene.check_tables(); });
  EXPECT_NE(m.find("m.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean [heat_transfer]?"), std::string::npos) << m;
  EXPECT_NO_THROW(SceneFile::parse("[run]\n[fluid.grid]\n[[walls]]\n", "ok.toml").check_tables());
}

}  // namespace
