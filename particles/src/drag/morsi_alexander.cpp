#include "drag/morsi_alexander.hpp"

#include <array>

namespace kiln::particles {

namespace {

struct Band {
  double re_max, a1, a2, a3;
};

// Morsi & Alexander 1972, Table 1 (as tabulated in the ANSYS Fluent theory guide, eq. 12-57).
constexpr std::array<Band, 8> ranges{{
    {0.1, 0.0, 24.0, 0.0},
    {1.0, 3.690, 22.73, 0.0903},
    {10.0, 1.222, 29.1667, -3.8889},
    {100.0, 0.6167, 46.50, -116.67},
    {1000.0, 0.3644, 98.33, -2778.0},
    {5000.0, 0.357, 148.62, -4.75e4},
    {10000.0, 0.46, -490.546, 57.87e4},
    {1e300, 0.5191, -1662.5, 5.4167e6},
}};

}  // namespace

double morsi_alexander_cd_re(double re) {
  for (const auto& r : ranges)
    if (re < r.re_max) return r.a1 * re + r.a2 + (r.a3 != 0.0 ? r.a3 / re : 0.0);
  const auto& r = ranges.back();
  return r.a1 * re + r.a2 + r.a3 / re;
}

}  // namespace kiln::particles
