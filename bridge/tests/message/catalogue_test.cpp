// The field catalogue exists three times: C++ (fields.cpp), Python (kiln_bridge/catalogue.py) and
// the table in PROTOCOL.md section 5, which foreign codes read. This test keeps them identical,
// value ranges included.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <ostream>
#include <limits>
#include <string>
#include <vector>

#include "kiln/bridge/fields.hpp"

namespace kiln::bridge {
namespace {

struct Row {
  std::string name, unit, direction;
  int components;
  double lowest = 0, highest = 0;
  bool lowest_open = false, highest_open = false;
  friend bool operator==(const Row&, const Row&) = default;
  friend void PrintTo(const Row& r, std::ostream* os) {
    *os << r.name << " " << r.components << " " << r.unit << " " << r.direction << " " << (r.lowest_open ? '(' : '[')
        << r.lowest << ", " << r.highest << (r.highest_open ? ')' : ']');
  }
};

std::vector<Row> cpp_rows() {
  std::vector<Row> rows;
  for (const auto& e : catalogue())
    rows.push_back({std::string(e.name), std::string(e.unit),
                    e.direction == Direction::fluid_to_particles ? "fluid_to_particles" : "particles_to_fluid",
                    e.components, e.range.lowest, e.range.highest,
                    // an infinite end is open however the library marks it ("finite" is all it asks)
                    e.range.lowest_open || std::isinf(e.range.lowest), e.range.highest_open || std::isinf(e.range.highest)});
  return rows;
}

/// "[50, 1e4]", "(0, 1e3]", "(-inf, inf)" as a ValueRange (a row's range fields set).
Row with_range(Row r, const std::string& interval) {
  const auto comma = interval.find(',');
  r.lowest_open = interval.front() == '(';
  r.highest_open = interval.back() == ')';
  r.lowest = std::stod(interval.substr(1, comma - 1));
  r.highest = std::stod(interval.substr(comma + 1, interval.size() - comma - 2));
  return r;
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
  // | gas_velocity | 3 | m/s | fluid → particles | [-1e4, 1e4] | ... |
  std::vector<Row> rows;
  for (const auto& l : lines_of("PROTOCOL.md")) {
    const auto c = cells_of(l);
    if (c.size() < 6 || c[1].empty() || c[1].find_first_not_of("0123456789") != std::string::npos) continue;
    const auto arrow = c[3].find(" → ");
    if (arrow == std::string::npos) continue;
    rows.push_back(with_range({c[0], c[2], c[3].substr(0, arrow) + "_to_" + c[3].substr(arrow + std::string(" → ").size()),
                               std::stoi(c[1])},
                              c[4]));
  }
  EXPECT_EQ(rows, cpp_rows());
}

TEST(Catalogue, PythonClientMatchesTheLibrary) {
  //     "gas_velocity": (3, "m/s", "fluid_to_particles", "[-1e4, 1e4]"),
  std::vector<Row> rows;
  for (const auto& l : lines_of("python/kiln_bridge/catalogue.py")) {
    const auto open = l.find(": (");
    if (l.rfind("    \"", 0) != 0 || open == std::string::npos) continue;
    rows.push_back(with_range({quoted(l, 0), quoted(l, 1), quoted(l, 2), std::stoi(l.substr(open + 3))}, quoted(l, 3)));
  }
  EXPECT_EQ(rows, cpp_rows());
}

TEST(Catalogue, RangesRefuseWhatNoGasIsAndNameTheFirstBadValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto T = value_range("gas_temperature");
  for (double bad : {nan, inf, -50.0, 0.0, 1e5}) EXPECT_FALSE(T.contains(bad)) << bad;
  for (double ok : {50.0, 293.15, 2000.0, 1e4}) EXPECT_TRUE(T.contains(ok)) << ok;
  const auto Y = value_range("vapour_mass_fraction");
  EXPECT_FALSE(Y.contains(1.5));
  EXPECT_FALSE(Y.contains(-1e-300));
  EXPECT_TRUE(Y.contains(1.0));
  EXPECT_FALSE(value_range("gas_pressure").contains(-1.0));
  EXPECT_FALSE(value_range("gas_pressure").contains(0.0));
  EXPECT_FALSE(value_range("gas_velocity").contains(1e200));
  EXPECT_FALSE(value_range("solid_volume_fraction").contains(1.0));
  EXPECT_TRUE(value_range("heat_source").contains(-1e300));
  EXPECT_FALSE(value_range("heat_source").contains(inf));
  EXPECT_FALSE(value_range("a_field_of_my_own").contains(nan));  // not in the catalogue: finite
  const std::vector<double> v{300.0, 301.0, nan, 1e5};
  EXPECT_EQ(first_value_outside(v, T), 2u);
  EXPECT_EQ(first_value_outside(std::span(v).first(2), T), std::nullopt);
  EXPECT_EQ(T.describe("K"), "finite and in [50, 10000] K");
  EXPECT_EQ(value_range("drag_coefficient").describe("kg/(m3 s)"), "finite and >= 0 kg/(m3 s)");
}

}  // namespace
}  // namespace kiln::bridge
