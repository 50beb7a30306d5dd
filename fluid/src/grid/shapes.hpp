#pragma once
// Regions of space named in a scene: boxes and cylinders. They mark solid cells ([[fluid.solid]]),
// place prescribed porosity and sources ([[fluid.prescribed.region]]) and boundary patches.
#include <array>
#include <string>

#include "kiln/scene/params.hpp"

namespace kiln::fluid {

struct Shape {
  enum class Kind { box, cylinder };
  Kind kind = Kind::box;
  std::array<double, 3> min_m{};  // box corners; for a cylinder the extent along its axis
  std::array<double, 3> max_m{};
  int axis = 2;                   // cylinder axis (0 x, 1 y, 2 z)
  std::array<double, 3> centre_m{};  // a point on the cylinder axis
  double radius_m = 0.0;
  bool invert = false;            // true: the region is everything outside the shape

  [[nodiscard]] bool contains(const std::array<double, 3>& x) const;
};

/// Reads `shape = "box" | "cylinder"` and its keys from a scene table:
///   box:      min_m = [x, y, z], max_m = [x, y, z]
///   cylinder: axis = "x"|"y"|"z", centre_m = [x, y, z], radius_m, optional length bounds
///             axis_min_m / axis_max_m (default unbounded)
///   both:     outside = true selects the complement (a drum: solid outside a cylinder).
Shape read_shape(const Params& p);

}  // namespace kiln::fluid
