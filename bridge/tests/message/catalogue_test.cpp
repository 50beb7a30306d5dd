// The field catalogue exists three times: C++ (fields.cpp), Python (kiln_bridge/catalogue.py) and
// the table in PROTOCOL.md section 5, which foreign codes read. This test keeps them identical.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "kiln/bridge/fields.hpp"

namespace kiln::bridge {
namespace {

struct Row {
  std::string name, unit, direction;
  int components;
  friend bool operator==(const Row&, const Row&) = default;
};

std::vector<Row> cpp_rows() {
  std::vector<Row> rows;
  for (const auto& e : catalogue())
    rows.push_back({std::string(e.name), std::string(e.unit),
                    e.direction == Direction::fluid_to_particles ? "fluid_to_particles" : "particles_to_fluid", e.components});
  return rows;
}

std::vector<std::string> lines_of(const std::string& file) {
  std::ifstream in(std::string(KILN_BRIDGE_SOURCE_DIR) + "/" + file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(Catalogue, ProtocolTableMatchesTheLibrary) {
  // | gas_velocity | 3 | m/s | fluid → particles | ... |
  const std::regex row(R"(^\| ([a-z_]+) \| (\d+) \| ([^|]+?) \| (fluid|particles) → (particles|fluid) \|)");
  std::vector<Row> rows;
  for (const auto& l : lines_of("PROTOCOL.md")) {
    std::smatch m;
    if (std::regex_search(l, m, row))
      rows.push_back({m[1], m[3], std::string(m[4]) + "_to_" + std::string(m[5]), std::stoi(m[2])});
  }
  EXPECT_EQ(rows, cpp_rows());
}

TEST(Catalogue, PythonClientMatchesTheLibrary) {
  //     "gas_velocity": (3, "m/s", "fluid_to_particles"),
  const std::regex row(R"re(^\s+"([a-z_]+)": \((\d+), "([^"]+)", "([a-z_]+)"\),)re");
  std::vector<Row> rows;
  for (const auto& l : lines_of("python/kiln_bridge/catalogue.py")) {
    std::smatch m;
    if (std::regex_search(l, m, row)) rows.push_back({m[1], m[3], m[4], std::stoi(m[2])});
  }
  EXPECT_EQ(rows, cpp_rows());
}

}  // namespace
}  // namespace kiln::bridge
