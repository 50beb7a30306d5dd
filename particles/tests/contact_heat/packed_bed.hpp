#pragma once
// The packed bed of the gas-gap conductivity tests (gas_gap_test.cpp, gas_gap_slow_test.cpp): the
// interior of cases/coke_silo/bed.csv, gas_gap at a unit gas conductivity, and the reference
// Zehner-Schluender conductivity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "contact_heat/gas_gap.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles::contact_heat {

// Zehner & Schluender (1970) for spheres (shape factor C = 1.25, no flattening, radiation or
// Smoluchowski term; VDI Heat Atlas 2010, D6.3 eq. 5-6): k_e/k_g for porosity eps, kappa = k_s/k_g.
inline double zehner_schluender(double eps, double kappa) {
  const double b = 1.25 * std::pow((1 - eps) / eps, 10.0 / 9.0), n = 1 - b / kappa;
  const double core = 2 / n * ((1 - 1 / kappa) * b / (n * n) * std::log(kappa / b) - (b + 1) / 2 - (b - 1) / n);
  return 1 - std::sqrt(1 - eps) + std::sqrt(1 - eps) * core;
}

inline std::vector<dem::Vec3> read_bed(const std::string& file) {
  std::ifstream in(file);
  std::vector<dem::Vec3> x;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream s(line);
    dem::Vec3 v;
    if (s >> v.x >> v.y >> v.z) x.push_back(v);
  }
  return x;
}

// The interior of the coke-silo bed (18,000 spheres of 60 mm settled by the DEM, periodic in z):
// x in (0.6, 3.0) m away from the side walls, 0.3 m off the floor and the free surface; the porosity
// by the centres inside a box well inside that cut.
struct CokeBed {
  static constexpr double r = 0.03, x0 = 0.6, x1 = 3.0, depth = 0.24;
  std::vector<dem::Vec3> x;
  double y_lo = 1e9, y_hi = -1e9, b_lo = 0, b_hi = 0, eps = 0;
  dem::Domain domain;
  CokeBed() {
    const auto all = read_bed(std::string(KILN_SOURCE_DIR) + "/cases/coke_silo/bed.csv");
    EXPECT_EQ(all.size(), 18000u);
    double top = 0;
    for (const auto& v : all) top = std::max(top, v.y);
    for (const auto& v : all)
      if (v.x > x0 && v.x < x1 && v.y > 0.3 && v.y < top - 0.3) x.push_back(v);
    for (const auto& v : x) y_lo = std::min(y_lo, v.y), y_hi = std::max(y_hi, v.y);
    b_lo = y_lo + 0.4, b_hi = y_hi - 0.4;
    const double bx0 = x0 + 0.2, bx1 = x1 - 0.2;
    std::size_t inside = 0;
    for (const auto& v : x) inside += (v.y > b_lo && v.y < b_hi && v.x > bx0 && v.x < bx1) ? 1 : 0;
    eps = 1 - static_cast<double>(inside) * (4.0 / 3.0 * M_PI * r * r * r) / ((b_hi - b_lo) * (bx1 - bx0) * depth);
    domain.lo = {0, 0, 0};
    domain.hi = {3.6, 12.0, depth};
    domain.periodic = {false, false, true};
  }
  [[nodiscard]] std::vector<double> radii() const { return std::vector<double>(x.size(), r); }
};

// gas_gap at k_g = 1 and k_s = kappa.
inline std::unique_ptr<GasGap> bed_model(double kappa) {
  const auto scene = SceneFile::parse("[contact_heat]\nmodel = \"gas_gap\"\ngas_conductivity_W_per_mK = 1.0\n", "bed.toml");
  auto model = std::make_unique<GasGap>(scene.table("contact_heat"));
  HeatMaterial m;
  m.conductivity_W_per_mK = kappa;
  model->configure(m);
  return model;
}

}  // namespace kiln::particles::contact_heat
