// Boundary conditions: what each type of side and patch holds after reading the scene, which faces
// a patch takes over, inlet schedules, the refusals, and the face kinds and prescribed velocities
// each type gives the staggered grid (a tiny 3 x 2 x 1 block).
#include <gtest/gtest.h>

#include <string>

#include "boundaries/boundaries.hpp"
#include "kiln/testing/error_of.hpp"
#include "equations/face_kinds.hpp"
#include "grid/grid.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::fluid {
namespace {

const std::string wall = R"({ type = "wall" })", symmetry = R"({ type = "symmetry" })";

/// [fluid.boundaries] with x_min and x_max given, walls in y (or y_max given) and symmetry in z.
std::string sides(const std::string& x_min, const std::string& x_max, const std::string& y_max = wall,
                  const std::string& y_min = wall) {
  return "[fluid.boundaries]\nx_min = " + x_min + "\nx_max = " + x_max + "\ny_min = " + y_min + "\ny_max = " + y_max +
         "\nz_min = " + symmetry + "\nz_max = " + symmetry + "\n";
}

const std::string open_channel = R"(
[fluid.boundaries]
x_min = { type = "inlet", normal_velocity_m_s = 0.5, temperature_K = 350.0, vapour_mass_fraction = 0.02 }
x_max = { type = "outlet", pressure_Pa = 1.0e5, backflow_temperature_K = 310.0 }
y_min = { type = "wall", temperature_K = 400.0 }
y_max = { type = "wall", velocity_m_s = [0.3, 0.0, 0.0] }
z_min = { type = "symmetry" }
z_max = { type = "symmetry" }
)";

struct Case {
  SceneFile scene;
  Grid grid;
  Boundaries boundaries;
};

// A 0.3 x 0.2 x 0.1 m block of 3 x 2 x 1 cells with the boundaries (and patches) of `text`.
Case read_case(const std::string& text, std::array<int, 3> cells = {3, 2, 1}) {
  auto scene = SceneFile::parse("[fluid]\n" + text, "boundaries_test.toml");
  const auto fluid = scene.table("fluid");
  Grid grid({0, 0, 0}, {0.3 / cells[0], 0.2 / cells[1], 0.1 / cells[2]}, cells);
  auto b = read_boundaries(fluid, grid.layout(), BoundaryDefaults{});
  read_boundary_patches(fluid, grid, BoundaryDefaults{}, b);
  return {std::move(scene), std::move(grid), std::move(b)};
}

TEST(Boundaries, EachTypeHoldsItsSceneValuesAndTheDefaults) {
  const auto c = read_case(open_channel);
  const auto& p = c.boundaries.patches();
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0].type, BoundaryType::inlet);
  EXPECT_EQ(p[0].velocity_m_s, (std::array<double, 3>{0.5, 0.0, 0.0}));
  EXPECT_EQ(p[0].temperature_K, 350.0);
  EXPECT_EQ(p[0].vapour_mass_fraction, 0.02);
  EXPECT_EQ(p[1].type, BoundaryType::outlet);
  EXPECT_EQ(p[1].pressure_Pa, 1.0e5);
  EXPECT_EQ(p[1].temperature_K, 310.0);
  EXPECT_EQ(p[1].vapour_mass_fraction, BoundaryDefaults{}.vapour_mass_fraction);
  EXPECT_EQ(p[2].type, BoundaryType::wall);
  EXPECT_EQ(p[2].temperature_K, 400.0);
  EXPECT_EQ(p[3].type, BoundaryType::wall);
  EXPECT_FALSE(p[3].temperature_K.has_value());  // adiabatic
  EXPECT_EQ(p[3].velocity_m_s, (std::array<double, 3>{0.3, 0.0, 0.0}));
  EXPECT_EQ(p[4].type, BoundaryType::symmetry);
  for (int s = 0; s < 6; ++s) EXPECT_EQ(c.boundaries.uniform(s), &p[static_cast<std::size_t>(s)]) << side_names[s];
  EXPECT_TRUE(c.boundaries.has(BoundaryType::inlet));
  EXPECT_FALSE(c.boundaries.has(BoundaryType::periodic));
  EXPECT_EQ(c.boundaries.periodic_directions(), (std::array<bool, 3>{false, false, false}));
}

TEST(Boundaries, InletOnAMaxSidePointsInwards) {
  const std::string periodic = R"({ type = "periodic" })";
  const auto c = read_case(sides(R"({ type = "outlet" })", R"({ type = "inlet", normal_velocity_m_s = 0.5 })", periodic, periodic));
  EXPECT_EQ(c.boundaries.patches()[1].velocity_m_s[0], -0.5);
  EXPECT_EQ(c.boundaries.patches()[1].temperature_K, BoundaryDefaults{}.temperature_K);
  EXPECT_EQ(c.boundaries.periodic_directions(), (std::array<bool, 3>{false, true, false}));
}

// A patch over y <= 0.1 m of x_min on a 3 x 4 x 2 block takes the faces whose centres it holds:
// rows j = 0 and 1 (centres 0.025, 0.075 m) of 4, in both z layers.
TEST(Boundaries, PatchTakesTheFacesWhoseCentresItCovers) {
  const auto c = read_case(open_channel + R"(
[[fluid.boundaries.patch]]
side = "x_min"
name = "slot"
type = "outlet"
min_m = [0.0, 0.0, 0.0]
max_m = [0.0, 0.1, 0.1]
)", {3, 4, 2});
  ASSERT_EQ(c.boundaries.patches().size(), 7u);
  EXPECT_EQ(c.boundaries.uniform(0), nullptr);
  EXPECT_NE(c.boundaries.uniform(1), nullptr);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(c.boundaries.at(0, 0, j, k).name, j < 2 ? "slot" : "x_min") << j << " " << k;
}

TEST(Boundaries, ScheduledInletIsLinearBetweenItsPointsAndHeldOutside) {
  auto c = read_case(sides(R"({ type = "outlet" })",
                           R"({ type = "inlet", schedule_time_s = [1.0, 3.0], schedule_normal_velocity_m_s = [0.2, 0.6] })"));
  const auto& inlet = c.boundaries.patches()[1];
  ASSERT_TRUE(inlet.scheduled());
  EXPECT_DOUBLE_EQ(inlet.scheduled_normal_velocity(0.0), 0.2);
  EXPECT_DOUBLE_EQ(inlet.scheduled_normal_velocity(2.5), 0.2 + 0.75 * 0.4);
  EXPECT_DOUBLE_EQ(inlet.scheduled_normal_velocity(9.0), 0.6);
  EXPECT_DOUBLE_EQ(inlet.velocity_m_s[0], -0.2);  // x_max: inwards is -x
  EXPECT_TRUE(c.boundaries.apply_schedules(2.0));
  EXPECT_DOUBLE_EQ(c.boundaries.patches()[1].velocity_m_s[0], -0.4);
}

std::string refusal(const std::string& text) {
  return kiln::testing::error_of([&] { (void)read_case(text); });
}

TEST(Boundaries, RefusesInconsistentSides) {
  const struct {
    std::string text, message;
  } cases[] = {
      {sides(R"({ type = "periodic" })", wall), "x_min is periodic, so x_max must be periodic too"},
      {sides(R"({ type = "inlet", normal_velocity_m_s = 1.0 })", wall), "no side or patch is an outlet"},
      {sides(R"({ type = "inlet", velocity_m_s = [-1.0, 0.0, 0.0] })", R"({ type = "outlet" })"),
       "needs a velocity pointing into the domain"},
      {sides(wall, wall, R"({ type = "wall", velocity_m_s = [0.0, 1.0, 0.0] })"),
       "a wall moves only along itself"},
      {"[fluid.boundaries]\nx_min = { type = \"wall\" }\n", "missing side x_max"},
      {sides(wall, R"({ type = "outlet" })") +
           "[[fluid.boundaries.patch]]\nside = \"x_min\"\ntype = \"inlet\"\nnormal_velocity_m_s = 1.0\n"
           "min_m = [0.0, 5.0, 5.0]\nmax_m = [0.0, 6.0, 6.0]\n",
       "covers the centre of no face of x_min"},
  };
  for (const auto& c : cases) {
    const auto m = refusal(c.text);
    EXPECT_NE(m.find(c.message), std::string::npos) << c.text << "\n" << m;
    EXPECT_NE(m.find("boundaries_test.toml:"), std::string::npos) << m;
  }
}

// The face kinds each type gives: inlet faces fixed at the inlet velocity, outlet faces "outlet",
// walls and symmetry fixed at zero normal velocity, interior faces solved for.
TEST(Boundaries, EachTypeGivesItsFaceKindAndNormalVelocity) {
  const auto c = read_case(open_channel);
  const auto& l = c.grid.layout();
  FlowState s;
  s.layout = l;
  for (int d = 0; d < 3; ++d) {
    s.u[d].assign(l.size, 9.0);
    s.face[d].assign(l.size, FaceKind::unknown);
  }
  classify_faces(c.grid, c.boundaries, s);
  auto face = [&](int i, int j, int k) { return static_cast<std::size_t>(l.at(i, j, k)); };
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(s.face[0][face(0, j, 0)], FaceKind::fixed);  // inlet
    EXPECT_EQ(s.u[0][face(0, j, 0)], 0.5);
    EXPECT_EQ(s.face[0][face(1, j, 0)], FaceKind::unknown);  // interior
    EXPECT_EQ(s.face[0][face(3, j, 0)], FaceKind::outlet);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.face[1][face(i, 0, 0)], FaceKind::fixed);  // wall
    EXPECT_EQ(s.u[1][face(i, 0, 0)], 0.0);
    EXPECT_EQ(s.face[1][face(i, 1, 0)], FaceKind::unknown);
    EXPECT_EQ(s.face[1][face(i, 2, 0)], FaceKind::fixed);  // moving wall: no flow through it
    EXPECT_EQ(s.u[1][face(i, 2, 0)], 0.0);
    for (const int k : {0, 1}) {
      EXPECT_EQ(s.face[2][face(i, 0, k)], FaceKind::fixed);  // symmetry
      EXPECT_EQ(s.u[2][face(i, 0, k)], 0.0);
    }
  }
}

}  // namespace
}  // namespace kiln::fluid
