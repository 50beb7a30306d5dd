// Scene-file reading: values, types, ranges and the file:line of every complaint.
#include <gtest/gtest.h>

#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/scene_file.hpp"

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

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Params, ReadsNumbersAndAcceptsIntegersAsFloats) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const auto gas = scene.table("gas");
  EXPECT_DOUBLE_EQ(gas.number("temperature_K", Range::positive()), 413.15);
  EXPECT_DOUBLE_EQ(gas.number("pressure_Pa"), 101325.0);
  EXPECT_DOUBLE_EQ(gas.number_or("velocity_m_per_s", 2.5), 2.5);
}

TEST(Params, OutOfRangeNamesFileLineKeyAndRange) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const std::string m = message_of([&] { (void)scene.table("drying").number("crust_porosity", Range::open(0, 1)); });
  EXPECT_NE(m.find("a.toml:9"), std::string::npos) << m;
  EXPECT_NE(m.find("[drying] crust_porosity"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 1)"), std::string::npos) << m;
}

TEST(Params, WrongTypeIsReported) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const std::string m = message_of([&] { (void)scene.table("drying").number("model"); });
  EXPECT_NE(m.find("a.toml:8"), std::string::npos) << m;
  EXPECT_NE(m.find("got a string"), std::string::npos) << m;
}

TEST(Params, MissingKeyPointsAtTheTable) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const std::string m = message_of([&] { (void)scene.table("gas").number("velocity_m_per_s"); });
  EXPECT_NE(m.find("a.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
}

TEST(Params, UnreadKeySuggestsTheClosestKnownKey) {
  const auto scene = SceneFile::parse("[gas]\ntemperature_K = 300\ntemprature_K = 310\n", "b.toml");
  (void)scene.table("gas").number("temperature_K");
  const std::string m = message_of([&] { scene.check_unread(); });
  EXPECT_NE(m.find("b.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'temperature_K'"), std::string::npos) << m;
}

TEST(Params, UnknownTopLevelTableIsRejected) {
  const auto scene = SceneFile::parse("[gass]\nx = 1\n", "c.toml");
  (void)scene.has("gas");
  const std::string m = message_of([&] { scene.check_unread(); });
  EXPECT_NE(m.find("unknown table"), std::string::npos) << m;
  EXPECT_NE(m.find("'gas'"), std::string::npos) << m;
}

TEST(Params, TablesOwnedByTheOtherProcessAreSkipped) {
  const auto scene = SceneFile::parse("[fluid]\nanything = 1\n", "d.toml");
  EXPECT_NO_THROW(scene.check_unread({"fluid"}));
}

TEST(Params, ArrayOfTablesHasIndexedPaths) {
  const auto scene = SceneFile::parse(kScene, "a.toml");
  const auto rows = scene.table("gas").tables("schedule");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].path(), "gas.schedule[0]");
  EXPECT_DOUBLE_EQ(rows[0].number("temperature_K"), 300.0);
}

TEST(Params, SyntaxErrorHasLine) {
  const std::string m = message_of([] { (void)SceneFile::parse("[gas]\ntemperature_K = = 3\n", "e.toml"); });
  EXPECT_NE(m.find("e.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST(Params, ChoiceListsAlternatives) {
  const auto scene = SceneFile::parse("[drag]\nmodel = \"shiller_naumann\"\n", "f.toml");
  const std::string m =
      message_of([&] { (void)scene.table("drag").choice("model", {"schiller_naumann", "gidaspow"}); });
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
  const std::string m = message_of([&] { (void)kiln::select<Toy>(toys, "toy", bad.table("toy")); });
  EXPECT_NE(m.find("g.toml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'coefficient'"), std::string::npos) << m;
}

}  // namespace
