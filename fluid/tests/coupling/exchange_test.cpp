// The fluid's side of the schema (which fields it offers for which equations) and the booking of
// received sources, without sockets.
#include <gtest/gtest.h>

#include <algorithm>

#include "coupling/exchange.hpp"
#include "kiln/bridge/fields.hpp"
#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

std::vector<std::string> read_names(const bridge::FieldOffer& o) {
  std::vector<std::string> n;
  for (const auto& r : o.reads) n.push_back(r.field.name);
  return n;
}

TEST(FluidOffer, ReadsOnlyTheSourcesOfTheEquationsItSolves) {
  FluidSettings s;
  EXPECT_EQ(read_names(coupling::fluid_offer(s)),
            (std::vector<std::string>{"solid_volume_fraction", "drag_coefficient", "drag_momentum_explicit", "heat_source",
                                      "vapour_source", "vapour_enthalpy_source"}));
  s.vapour = false;  // vapour_source still: the energy equation takes the vapour's latent heat out of its enthalpy
  EXPECT_EQ(read_names(coupling::fluid_offer(s)),
            (std::vector<std::string>{"solid_volume_fraction", "drag_coefficient", "drag_momentum_explicit", "heat_source",
                                      "vapour_source", "vapour_enthalpy_source"}));
  s.energy = false;
  const auto o = coupling::fluid_offer(s);
  EXPECT_EQ(read_names(o), (std::vector<std::string>{"solid_volume_fraction", "drag_coefficient", "drag_momentum_explicit"}));
  EXPECT_EQ(o.reads[0].need, bridge::Need::required);
  EXPECT_TRUE(std::all_of(o.reads.begin() + 1, o.reads.end(), [](const auto& r) { return r.need == bridge::Need::optional; }));
  EXPECT_EQ(o.writes.size(), 7u);  // every gas field, whatever the equations
}

bridge::Field field(std::string_view name, const std::vector<double>& v) {
  auto owner = std::make_shared<std::vector<double>>(v);
  return bridge::Field(bridge::catalogue_field(name), v.size(), {{0, std::span<const double>(*owner), owner}});
}

TEST(ApplySources, BooksValueTimesCellVolumeTimesWindowAndSetsTheInitialGasFraction) {
  std::string text = testing::cavity_scene(4, 100, 1.0);
  text.replace(text.find("energy = false"), 14, "energy = true");
  text += "\n[[fluid.solid]]\nshape = \"box\"\nmin_m = [0.0, 0.0, -1.0]\nmax_m = [0.25, 0.25, 1.0]\n";  // cell 0 solid
  FluidSolver s(SceneFile::parse(text));
  const std::size_t n = s.cells().cell_count();
  ASSERT_EQ(n, 16u);
  ASSERT_EQ(s.cells().solid[0], 1);
  std::vector<double> phi(n, 0.25), q(n, 100.0);
  q[0] = 7.0;  // into the solid cell: counted as received, not applied
  const bridge::Fields src({0, 0.0, 0.5, 0},
                           {field("solid_volume_fraction", phi), field("heat_source", q)});
  const double V = 0.25 * 0.25 * 0.25;  // 1 x 1 x 1/4 m, 4 x 4 x 1 cells
  const double stored_before = s.initial().mass.stored;
  const auto r = coupling::apply_sources(s, src, 0.5, true);
  EXPECT_NEAR(r.all.heat_J, (15 * 100.0 + 7.0) * V * 0.5, 1e-12);
  EXPECT_NEAR(r.solid_cells.heat_J, 7.0 * V * 0.5, 1e-15);
  EXPECT_NEAR(r.all.volume_time_m3s, 16 * 0.25 * V * 0.5, 1e-15);
  EXPECT_EQ(r.all.vapour_kg, 0.0);
  // the particles are there at t = 0: the initial storage holds 3/4 of the gas
  EXPECT_NEAR(s.initial().mass.stored, 0.75 * stored_before, 1e-12 * stored_before);
  s.advance(0.0, 0.5);
  EXPECT_NEAR(s.totals().energy.source, 15 * 100.0 * V * 0.5, 1e-9);
  EXPECT_THROW(coupling::apply_sources(s, src, 0.5, true), FluidError);  // "initial" only before the first step
}

}  // namespace
}  // namespace kiln::fluid
