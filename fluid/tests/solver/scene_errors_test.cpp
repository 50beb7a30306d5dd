// Bad scene input is reported with file:line, the table, the key and what was expected.
#include <gtest/gtest.h>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

std::string error_of(const std::string& text) {
  try {
    const auto scene = SceneFile::parse(text, "bad.toml");
    FluidSolver s(scene);
    scene.check_unread(SceneTables::particles_only());
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneErrors, NamesFileLineAndKey) {
  std::string text = testing::cavity_scene(8, 100, 1.0);
  // a viscosity of zero is out of range
  std::string bad = text;
  bad.replace(bad.find("viscosity_Pa_s = 0.01"), 21, "viscosity_Pa_s = 0.0");
  const auto m1 = error_of(bad);
  EXPECT_NE(m1.find("bad.toml:"), std::string::npos) << m1;
  EXPECT_NE(m1.find("viscosity_Pa_s"), std::string::npos) << m1;

  // a missing side
  bad = text;
  bad.erase(bad.find("z_max = "), bad.find('\n', bad.find("z_max = ")) - bad.find("z_max = "));
  const auto m2 = error_of(bad);
  EXPECT_NE(m2.find("z_max"), std::string::npos) << m2;

  // one periodic side only
  bad = text;
  bad.replace(bad.find("x_min = { type = \"wall\" }"), 25, "x_min = { type = \"periodic\" }");
  const auto m3 = error_of(bad);
  EXPECT_NE(m3.find("periodic"), std::string::npos) << m3;

  // a misspelt key is rejected with a suggestion
  bad = text;
  bad.replace(bad.find("courant = "), 10, "courrant = ");
  const auto m4 = error_of(bad);
  EXPECT_NE(m4.find("courrant"), std::string::npos) << m4;
  EXPECT_NE(m4.find("bad.toml:"), std::string::npos) << m4;

  // an unknown model lists the valid ones
  bad = text;
  bad.replace(bad.find("model = \"constant\""), 18, "model = \"ideal\"");
  const auto m5 = error_of(bad);
  EXPECT_NE(m5.find("humid_air"), std::string::npos) << m5;
}

}  // namespace
}  // namespace kiln::fluid
