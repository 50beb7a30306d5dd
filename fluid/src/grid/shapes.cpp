#include "grid/shapes.hpp"

#include <cmath>
#include <limits>

#include "kiln/scene/quantities.hpp"
#include "kiln/scene/vectors.hpp"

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
    const auto lo = read_point(p, "min_m");
    const auto hi = read_point(p, "max_m");
    for (int d = 0; d < 3; ++d) {
      s.min_m[d] = lo[d];
      s.max_m[d] = hi[d];
      if (hi[d] < lo[d]) p.fail("max_m", "each max_m component must be >= the min_m component");
    }
  } else {
    s.kind = Shape::Kind::cylinder;
    const std::string axis = p.choice("axis", {"x", "y", "z"});
    s.axis = axis[0] - 'x';
    const auto c = read_point(p, "centre_m");
    for (int d = 0; d < 3; ++d) {
      s.centre_m[d] = c[d];
      s.min_m[d] = -inf;
      s.max_m[d] = inf;
    }
    s.radius_m = p.number("radius_m", quantity::length_m);
    s.min_m[s.axis] = p.number_or("axis_min_m", -inf, quantity::coordinate_m);
    s.max_m[s.axis] = p.number_or("axis_max_m", inf, quantity::coordinate_m);
  }
  s.invert = p.boolean_or("outside", false);
  return s;
}

}  // namespace kiln::fluid
