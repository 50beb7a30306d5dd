// Bad scene input is reported with file:line, the table, the key and what was expected.
#include <gtest/gtest.h>

#include "output/field_writer.hpp"
#include "kiln/testing/error_of.hpp"
#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

std::string error_of(const std::string& text) {
  return kiln::testing::error_of([&] {
    const auto scene = SceneFile::parse(text, "bad.toml");
    FluidSolver s(scene);
    scene.check_unread(SceneTables::particles_only());
  });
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

// An unknown density form of humid_air is refused at its key, listing the three forms; the
// constant model has none.
TEST(SceneErrors, UnknownDensityFormListsTheForms) {
  std::string text = testing::cavity_scene(8, 100, 1.0);
  text.replace(text.find("[fluid.gas]"), text.find("[", text.find("[fluid.gas]") + 1) - text.find("[fluid.gas]"),
               testing::humid_air_gas(300.0) + "density = \"ideal\"\n");
  const auto m = error_of(text);
  EXPECT_NE(m.find("bad.toml:"), std::string::npos) << m;
  EXPECT_NE(m.find("density"), std::string::npos) << m;
  EXPECT_NE(m.find("ideal_gas"), std::string::npos) << m;
  EXPECT_NE(m.find("boussinesq"), std::string::npos) << m;
  std::string constant = testing::cavity_scene(8, 100, 1.0);
  constant.replace(constant.find("model = \"constant\""), 18, "model = \"constant\"\ndensity = \"ideal_gas\"");
  EXPECT_NE(error_of(constant).find("density"), std::string::npos);
}

// Issue 13, item 9: two inlets and no outlet, an inlet speed of 1e308 and a reference temperature
// of 1e-300 were all reported, after a step, as "vapour_source larger than the gas can hold"; an
// inlet at 1e308 K was blamed on relative_humidity. Each is now refused at its key.
TEST(SceneErrors, EachBadInletIsBlamedOnItsOwnKey) {
  const std::string text = testing::cavity_scene(8, 100, 1.0);
  std::string bad = text;
  bad.replace(bad.find("x_min = { type = \"wall\" }"), 25, "x_min = { type = \"inlet\", normal_velocity_m_s = 0.1 }");
  bad.replace(bad.find("x_max = { type = \"wall\" }"), 25, "x_max = { type = \"inlet\", normal_velocity_m_s = 0.1 }");
  const auto no_outlet = error_of(bad);
  EXPECT_NE(no_outlet.find("inlet x_min, x_max but no side or patch is an outlet"), std::string::npos) << no_outlet;

  bad = text;
  bad.replace(bad.find("x_min = { type = \"wall\" }"), 25, "x_min = { type = \"inlet\", normal_velocity_m_s = 1e308 }");
  bad.replace(bad.find("x_max = { type = \"wall\" }"), 25, "x_max = { type = \"outlet\" }");
  const auto fast = error_of(bad);
  EXPECT_NE(fast.find("[fluid.boundaries.x_min] normal_velocity_m_s: value 1e+308 is out of range"), std::string::npos)
      << fast;

  bad = text;
  bad.replace(bad.find("x_min = { type = \"wall\" }"), 25,
              "x_min = { type = \"inlet\", normal_velocity_m_s = 0.1, temperature_K = 1e308, relative_humidity = 0.5 }");
  bad.replace(bad.find("x_max = { type = \"wall\" }"), 25, "x_max = { type = \"outlet\" }");
  const auto hot = error_of(bad);
  EXPECT_NE(hot.find("[fluid.boundaries.x_min] temperature_K: value 1e+308 is out of range"), std::string::npos) << hot;
}

// A patch or a probe outside the grid was ignored (issue 13, item 3).
TEST(SceneErrors, APatchOrAProbeOutsideTheGridIsRefusedWithTheGridsExtent) {
  std::string text = testing::cavity_scene(8, 100, 1.0);
  const auto patch = error_of(text + "[[fluid.boundaries.patch]]\nside = \"x_min\"\nmin_m = [0, 2, 0]\n"
                                     "max_m = [0, 3, 1]\ntype = \"wall\"\n");
  EXPECT_NE(patch.find("box x 0..0, y 2..3, z 0..1 m covers the centre of no face of x_min: "
                       "the grid spans x 0..1, y 0..1, z 0..0.125 m"),
            std::string::npos)
      << patch;
  const auto scene = SceneFile::parse(text + "[[fluid.output.probe]]\nposition_m = [0.5, 5.0, 0.05]\n", "probe.toml");
  const FluidSolver solver(scene);
  try {
    (void)read_output_settings(scene.table("fluid"), 1.0, solver.grid());
    ADD_FAILURE() << "a probe outside the grid was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("(0.5, 5, 0.05) m is outside the grid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kiln::fluid
