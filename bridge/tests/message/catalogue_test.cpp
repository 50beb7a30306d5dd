// The field catalogue exists three times: C++ (fields.cpp), Python (kiln_bridge/catalogue.py) and
// the table in PROTOCOL.md section 5, which foreign codes read. This test keeps them identical.
#include <gtest/gtest.h>

#include <fstream>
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

/// The cells of a Markdown table row, trimmed ("| a | b |" -> {"a", "b"}).
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t at = line.find('|');
  while (at != std::string::npos) {
    const std::size_t next = line.find('|', at + 1);
    if (next == std::string::npos) break;
    std::string c = line.substr(at + 1, next - at - 1);
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
    cells.push_back(c);
    at = next;
  }
  return cells;
}

/// Text between the n-th pair of double quotes of a line ("" when there is none).
std::string quoted(const std::string& line, int n) {
  std::size_t at = 0;
  for (int i = 0; i <= n; ++i) {
    at = line.find('"', at);
    if (at == std::string::npos) return "";
    const std::size_t end = line.find('"', at + 1);
    if (end == std::string::npos) return "";
    if (i == n) return line.substr(at + 1, end - at - 1);
    at = end + 1;
  }
  return "";
}

TEST(Catalogue, ProtocolTableMatchesTheLibrary) {
  // | gas_velocity | 3 | m/s | fluid → particles | ... |
  std::vector<Row> rows;
  for (const auto& l : lines_of("PROTOCOL.md")) {
    const auto c = cells_of(l);
    if (c.size() < 5 || c[1].empty() || c[1].find_first_not_of("0123456789") != std::string::npos) continue;
    const auto arrow = c[3].find(" → ");
    if (arrow == std::string::npos) continue;
    rows.push_back({c[0], c[2], c[3].substr(0, arrow) + "_to_" + c[3].substr(arrow + std::string(" → ").size()),
                    std::stoi(c[1])});
  }
  EXPECT_EQ(rows, cpp_rows());
}

TEST(Catalogue, PythonClientMatchesTheLibrary) {
  //     "gas_velocity": (3, "m/s", "fluid_to_particles"),
  std::vector<Row> rows;
  for (const auto& l : lines_of("python/kiln_bridge/catalogue.py")) {
    const auto open = l.find(": (");
    if (l.rfind("    \"", 0) != 0 || open == std::string::npos) continue;
    rows.push_back({quoted(l, 0), quoted(l, 1), quoted(l, 2), std::stoi(l.substr(open + 3))});
  }
  EXPECT_EQ(rows, cpp_rows());
}

}  // namespace
}  // namespace kiln::bridge
