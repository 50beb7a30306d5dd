// Every DEM model family: unique names, a reference for each row, and each row's documented TOML
// example builds the model (the same examples docs/models.md shows).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "contact/registry.hpp"
#include "contact_heat/registry.hpp"
#include "insertion/insertion.hpp"
#include "kiln/scene/scene_file.hpp"
#include "walls/registry.hpp"

namespace kiln::particles {
namespace {

template <class Model>
void check_rows(std::span<const ModelEntry<Model>> rows) {
  std::set<std::string_view> names;
  for (const auto& r : rows) {
    EXPECT_TRUE(names.insert(r.name).second) << "duplicate " << r.name;
    EXPECT_FALSE(r.reference.empty()) << r.name;
    EXPECT_FALSE(r.example.empty()) << r.name;
  }
}

TEST(DemRegistries, EveryContactAndHeatModelBuildsFromItsExample) {
  check_rows(contact::contact_models());
  check_rows(contact_heat::contact_heat_models());
  for (const auto& r : contact::contact_models()) {
    const auto scene = SceneFile::parse("[contact]\n" + std::string(r.example) + "\n", "example.toml");
    EXPECT_NE(select<contact::ContactModel>(contact::contact_models(), "contact", scene.table("contact")), nullptr);
  }
  for (const auto& r : contact_heat::contact_heat_models()) {
    const auto scene = SceneFile::parse("[contact_heat]\n" + std::string(r.example) + "\n", "example.toml");
    EXPECT_NE(select<contact_heat::ContactHeatModel>(contact_heat::contact_heat_models(), "contact_heat",
                                                     scene.table("contact_heat")),
              nullptr);
  }
}

TEST(DemRegistries, EveryWallAndInsertionTypeBuildsFromItsExample) {
  check_rows(walls::wall_types());
  check_rows(insertion::insertion_types());
  // The mesh example names hopper.stl next to the scene: give it one triangle; the file example bed.csv.
  const auto dir = std::filesystem::temp_directory_path() / "kiln_registry_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "hopper.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                       "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  std::ofstream(dir / "bed.csv") << "x_m,y_m,z_m\n0,0,0.1\n";  // the file example's particles
  for (const auto& r : walls::wall_types()) {
    const auto scene = SceneFile::parse("[[walls]]\n" + std::string(r.example) + "\n", (dir / "example.toml").string());
    EXPECT_EQ(walls::walls_from_scene(scene).size(), 1u) << r.name;
  }
  for (const auto& r : insertion::insertion_types()) {
    const auto scene = SceneFile::parse("[[insertion]]\n" + std::string(r.example) + "\n", (dir / "example.toml").string());
    const auto tables = scene.root().tables("insertion");
    EXPECT_NE(select<insertion::Inserter>(insertion::insertion_types(), "insertion", tables[0], "type"), nullptr);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kiln::particles
