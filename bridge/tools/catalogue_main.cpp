// kiln-bridge-catalogue: prints the field catalogue of kiln/bridge/fields.hpp, the one source of the
// exchanged fields, as the table of PROTOCOL.md section 5 (`markdown`) or as the JSON the Python
// client loads (`json`, python/kiln_bridge/catalogue.json). bridge/tests/message/check_catalogue_tables.py
// checks that both checked-in copies are what this prints; after a change to the catalogue:
//   kiln-bridge-catalogue json > bridge/python/kiln_bridge/catalogue.json
//   kiln-bridge-catalogue markdown   (and paste the rows into PROTOCOL.md section 5)
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "kiln/bridge/fields.hpp"

namespace {

using kiln::bridge::CatalogueEntry;
using kiln::bridge::Direction;

/// 50 -> "50", 10000 -> "1e4", 0.01 -> "1e-2", inf -> "inf": the way PROTOCOL.md writes bounds.
std::string bound(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const double a = std::abs(v);
  const double e = std::round(std::log10(a));
  if (a > 0 && std::abs(e) >= 2 && std::pow(10.0, e) == a) return fmt::format("{}1e{}", v < 0 ? "-" : "", e);
  return fmt::format("{:g}", v);
}

/// "[50, 1e4]", "(0, 1e3]", "[0, inf)": an infinite end is open (it bounds nothing but finiteness).
std::string interval(const kiln::bridge::ValueRange& r) {
  const bool low_open = r.lowest_open || std::isinf(r.lowest), high_open = r.highest_open || std::isinf(r.highest);
  return fmt::format("{}{}, {}{}", low_open ? '(' : '[', bound(r.lowest), bound(r.highest), high_open ? ')' : ']');
}

std::string_view direction(Direction d, bool arrow) {
  if (d == Direction::fluid_to_particles) return arrow ? "fluid → particles" : "fluid_to_particles";
  return arrow ? "particles → fluid" : "particles_to_fluid";
}

void markdown() {
  std::puts("| name | comp. | unit | direction | range | meaning |");
  std::puts("|---|---:|---|---|---|---|");
  for (const CatalogueEntry& e : kiln::bridge::catalogue())
    fmt::print("| {} | {} | {} | {} | {} | {} |\n", e.name, e.components, e.unit, direction(e.direction, true),
               interval(e.range), e.meaning);
}

void json() {
  std::puts("[");
  const auto all = kiln::bridge::catalogue();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& e = all[i];
    fmt::print("  {{\"name\": \"{}\", \"components\": {}, \"unit\": \"{}\", \"direction\": \"{}\", \"range\": \"{}\", "
               "\"meaning\": \"{}\"}}{}\n",
               e.name, e.components, e.unit, direction(e.direction, false), interval(e.range), e.meaning,
               i + 1 < all.size() ? "," : "");
  }
  std::puts("]");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view what = argc == 2 ? argv[1] : "";
  if (what == "markdown") {
    markdown();
  } else if (what == "json") {
    json();
  } else {
    std::fputs("usage: kiln-bridge-catalogue markdown|json\n", stderr);
    return 2;
  }
  return 0;
}
