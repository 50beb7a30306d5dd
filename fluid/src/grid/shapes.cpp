#include "grid/shapes.hpp"

#include <cmath>
#include <limits>

namespace kiln::fluid {

bool Shape::contains(const std::array<double, 3>& x) const {
  bool in = false;
  if (kind == Kind::box) {
    in = true;
    for (int d = 0; d < 3; ++d) in = in && x[d] >= min_m[d] && x[d] <= max_m[d];
  } else {
    const int a = (axis + 1) % 3;
    const int b = (axis + 2) % 3;
    const double da = x[a] - centre_m[a];
    const double db = x[b] - centre_m[b];
    in = da * da + db * db <= radius_m * radius_m && x[axis] >= min_m[axis] && x[axis] <= max_m[axis];
  }
  return in != invert;
}

Shape read_shape(const Params& p) {
  Shape s;
  const std::string kind = p.choice("shape", {"box", "cylinder"});
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (kind == "box") {
    s.kind = Shape::Kind::box;
    const auto lo = p.numbers("min_m", Range::any(), 3);
    const auto hi = p.numbers("max_m", Range::any(), 3);
    for (int d = 0; d < 3; ++d) {
      s.min_m[d] = lo[d];
      s.max_m[d] = hi[d];
      if (hi[d] < lo[d]) p.fail("max_m", "each max_m component must be >= the min_m component");
    }
  } else {
    s.kind = Shape::Kind::cylinder;
    const std::string axis = p.choice("axis", {"x", "y", "z"});
    s.axis = axis[0] - 'x';
    const auto c = p.numbers("centre_m", Range::any(), 3);
    for (int d = 0; d < 3; ++d) {
      s.centre_m[d] = c[d];
      s.min_m[d] = -inf;
      s.max_m[d] = inf;
    }
    s.radius_m = p.number("radius_m", Range::positive());
    s.min_m[s.axis] = p.number_or("axis_min_m", -inf);
    s.max_m[s.axis] = p.number_or("axis_max_m", inf);
  }
  s.invert = p.boolean_or("outside", false);
  return s;
}

}  // namespace kiln::fluid
