// Walls: STL reading (ASCII and binary) and contact through a tessellated floor, rotating drum
// (belt friction, baffle kinematics) and cylinder geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "contact/hertz_mindlin.hpp"
#include "dem/dem_test_support.hpp"
#include "walls/cylinder_wall.hpp"
#include "walls/mesh_wall.hpp"

namespace kiln::particles::dem {
namespace {

using walls::Triangle;

// The square [-a, a]^2 at z = 0 as two triangles sharing the diagonal x = y.
std::vector<Triangle> square(double a) {
  return {Triangle{{Vec3{-a, -a, 0}, Vec3{a, -a, 0}, Vec3{a, a, 0}}},
          Triangle{{Vec3{-a, -a, 0}, Vec3{a, a, 0}, Vec3{-a, a, 0}}}};
}

std::filesystem::path write_ascii(const std::vector<Triangle>& tris) {
  const auto path = std::filesystem::temp_directory_path() / "kiln_square_ascii.stl";
  std::ofstream out(path);
  out << "solid square\n";
  for (const auto& t : tris) {
    out << " facet normal 0 0 1\n  outer loop\n";
    for (const auto& v : t.v) out << "   vertex " << v.x << ' ' << v.y << ' ' << v.z << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid square\n";
  return path;
}

std::filesystem::path write_binary(const std::vector<Triangle>& tris) {
  const auto path = std::filesystem::temp_directory_path() / "kiln_square_binary.stl";
  std::ofstream out(path, std::ios::binary);
  char header[80] = "solid but binary";  // binary files may start with "solid" too
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12] = {0, 0, 1};
    for (int v = 0; v < 3; ++v) {
      rec[3 + 3 * v] = static_cast<float>(t.v[static_cast<std::size_t>(v)].x);
      rec[4 + 3 * v] = static_cast<float>(t.v[static_cast<std::size_t>(v)].y);
      rec[5 + 3 * v] = static_cast<float>(t.v[static_cast<std::size_t>(v)].z);
    }
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return path;
}

TEST(Stl, ReadsAsciiAndBinaryFilesWithTheSameTriangles) {
  const auto tris = square(0.05);
  for (const auto& path : {write_ascii(tris), write_binary(tris)}) {
    const auto read = walls::read_stl(path);
    ASSERT_EQ(read.size(), 2u) << path;
    for (std::size_t t = 0; t < 2; ++t)
      for (std::size_t v = 0; v < 3; ++v) {
        EXPECT_NEAR(read[t].v[v].x, tris[t].v[v].x, 1e-7);
        EXPECT_NEAR(read[t].v[v].y, tris[t].v[v].y, 1e-7);
      }
    std::filesystem::remove(path);
  }
}

std::string stl_error(const std::filesystem::path& path) {
  try {
    (void)walls::read_stl(path);
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "read without error";
}

std::filesystem::path with_bytes(const std::filesystem::path& path, const std::function<void(std::string&)>& change) {
  std::stringstream buf;
  buf << std::ifstream(path, std::ios::binary).rdbuf();
  std::string data = buf.str();
  change(data);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data;
  return path;
}

// Issue 13, item 9: a binary STL with a NaN vertex said "cannot create std::vector larger than
// max_size()"; every malformed STL now names what is wrong with it.
TEST(Stl, MalformedFilesAreRefusedWithTheReason) {
  const auto tris = square(0.05);
  const auto nan_vertex = with_bytes(write_binary(tris), [](std::string& d) {
    const float nan = std::nanf("");
    std::memcpy(d.data() + 84 + 12 + 4, &nan, 4);  // triangle 1, vertex 1, y
  });
  EXPECT_NE(stl_error(nan_vertex).find("vertex 1 of triangle 1 is (-0.05, nan, 0): not finite"), std::string::npos);
  const auto truncated = with_bytes(write_binary(tris), [](std::string& d) { d.resize(d.size() - 10); });
  EXPECT_NE(stl_error(truncated).find("header says 2 triangles, which take 184 bytes, but the file holds 174"),
            std::string::npos);
  const auto huge_count = with_bytes(write_binary(tris), [](std::string& d) {
    const std::uint32_t n = 0xFFFFFFFF;
    std::memcpy(d.data() + 80, &n, 4);
  });
  EXPECT_NE(stl_error(huge_count).find("4294967295 triangles"), std::string::npos);
  const auto two_vertices = with_bytes(write_ascii(tris), [](std::string& d) {
    d.erase(d.find("   vertex"), d.find('\n', d.find("   vertex")) + 1 - d.find("   vertex"));
  });
  EXPECT_NE(stl_error(two_vertices).find("facet 1 has 2 vertices"), std::string::npos);
  const auto word = with_bytes(write_ascii(tris), [](std::string& d) { d.replace(d.find("vertex ") + 7, 5, "abc  "); });
  EXPECT_NE(stl_error(word).find("is not three numbers"), std::string::npos);
  const auto flat = write_ascii({Triangle{{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}}}});
  EXPECT_NE(stl_error(flat).find("zero area"), std::string::npos);
}

// A sphere pressed by overlap delta onto the tessellated floor feels the Hertz force of one
// contact (rotary-drum seed eq. 7, R* = r, wall of the particle's material), also exactly on the
// shared diagonal edge, where two triangles report the same closest point.
TEST(StlWall, SphereOnTheSharedEdgeFeelsOneHertzContact) {
  const double r = 2e-3, delta = 2e-5, m = testing::sphere_mass(r, 2500);
  const double expected = contact::hertz_normal_force(contact::effective_modulus(1e8, 0.3, 1e8, 0.3), r, delta);
  for (const Vec3 at : {Vec3{0.01, -0.02, 0}, Vec3{0.01, 0.01, 0}, Vec3{0, 0, 0}}) {  // face, edge, centre vertex
    std::vector<std::unique_ptr<walls::Wall>> w;
    w.push_back(std::make_unique<walls::MeshWall>(square(0.05)));
    DemSystem dem(testing::settings(1e-9), testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\n"
                                                                  "poisson_ratio = 0.3\nrestitution = 1.0\nfriction = 0.3"),
                  std::move(w));
    dem.set_threads(1);
    dem.add({{at.x, at.y, r - delta}, {}, {}, r, m});
    dem.step();
    EXPECT_NEAR(dem.force(0).z, expected, 1e-3 * expected) << "at " << at.x << ", " << at.y;
  }
}

TEST(StlWall, DroppedSphereReboundsFromTheMeshAsFromAPlane) {
  const double r = 2e-3, m = testing::sphere_mass(r, 2500);
  const auto mesh_path = write_binary(square(0.05));
  double rebound[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    std::vector<std::unique_ptr<walls::Wall>> w;
    if (k == 0) w = testing::floor_at(0.0);
    else w.push_back(std::make_unique<walls::MeshWall>(walls::read_stl(mesh_path)));
    DemSystem dem(testing::settings(2e-7), testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\n"
                                                                  "poisson_ratio = 0.3\nrestitution = 0.7\nfriction = 0.3"),
                  std::move(w));
    dem.set_threads(1);
    dem.add({{0.003, 0.003, r + 1e-5}, {0, 0, -0.5}, {}, r, m});  // lands on the diagonal
    for (int s = 0; s < 20000; ++s) dem.step();
    rebound[k] = dem.velocity(0).z;
  }
  EXPECT_NEAR(rebound[0], 0.35, 1e-3);  // plane: restitution 0.7 (Hertz damping, eq. 8 and 11)
  EXPECT_NEAR(rebound[1], rebound[0], 1e-9);
  std::filesystem::remove(mesh_path);
}

std::string drum(double omega, int baffles) {
  return "type = \"drum\"\nbase_m = [0, 0, 0]\naxis = [0, 0, 1]\nradius_m = 0.1\nlength_m = 0.05\n"
         "angular_velocity_rad_per_s = " + std::to_string(omega) + "\nbaffles = " + std::to_string(baffles) +
         (baffles ? "\nbaffle_height_m = 0.02\nbaffle_thickness_m = 0.002" : "") + "\ncaps = false";
}

std::unique_ptr<walls::Wall> make_drum(double omega, int baffles) {
  const auto scene = SceneFile::parse("[drum]\n" + drum(omega, baffles) + "\n", "drum.toml");
  return std::make_unique<walls::CylinderWall>(scene.table("drum"), true);
}

// A sphere at rest on the bottom of a turning drum is dragged by friction until it rolls without
// slip on the moving surface: from m dv = f dt, I dw = r f dt (I = 2/5 m r^2) and the no-slip
// condition v + w r = U it then moves at v = (2/7) U, U = omega R the surface speed.
TEST(Drum, TurningWallDragsAParticleToTwoSeventhsOfTheSurfaceSpeed) {
  const double r = 3e-3, m = testing::sphere_mass(r, 1000), omega = 1.0, R = 0.1, g = 9.81;
  std::vector<std::unique_ptr<walls::Wall>> w;
  w.push_back(make_drum(omega, 0));
  DemSystem dem(testing::settings(1e-6, {0, -g, 0}), testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e7\n"
                                                                            "poisson_ratio = 0.3\nrestitution = 0.3\nfriction = 1.0"),
                std::move(w));
  dem.set_threads(1);
  const double delta = std::pow(3.0 * m * g / (4.0 * contact::effective_modulus(1e7, 0.3, 1e7, 0.3) * std::sqrt(r)), 2.0 / 3.0);
  dem.add({{0, -(R - r + delta), 0.025}, {}, {}, r, m});
  for (int k = 0; k < 5000; ++k) dem.step();  // slip ends after (2/7) U / (mu g) = 2.9 ms
  const double expected = 2.0 / 7.0 * omega * R;
  std::printf("[oracle] drum: particle speed %.6f m/s, expected %.6f m/s\n", dem.velocity(0).x, expected);
  EXPECT_NEAR(dem.velocity(0).x, expected, 1e-2 * expected);
}

// A baffle turning at omega reaches a particle at angle phi_p and radius rho when its face is one
// particle radius away: omega t = phi_p - asin((r + t_b/2) / rho).
TEST(Drum, BafflesTurnWithTheDrumAndHitTheParticleOnTime) {
  const double r = 2e-3, m = testing::sphere_mass(r, 1000), omega = 2.0, rho = 0.09, phi = 0.5;
  std::vector<std::unique_ptr<walls::Wall>> w;
  w.push_back(make_drum(omega, 1));
  DemSystem dem(testing::settings(1e-5), testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e7\n"
                                                                "poisson_ratio = 0.3\nrestitution = 0.3\nfriction = 0.3"),
                std::move(w));
  dem.set_threads(1);
  dem.add({{rho * std::cos(phi), rho * std::sin(phi), 0.025}, {}, {}, r, m});
  const double expected = (phi - std::asin((r + 0.001) / rho)) / omega;
  double hit = -1;
  for (int k = 0; k < 40000 && hit < 0; ++k) {
    dem.step();
    if (norm(dem.velocity(0)) > 0) hit = dem.time();
  }
  EXPECT_NEAR(hit, expected, 2e-5);
}

TEST(Cylinder, InnerAndOuterSurfacesPointTheirNormalsAtTheParticles) {
  const auto scene = SceneFile::parse("[a]\ntype = \"cylinder\"\nbase_m = [0, 0, 0]\naxis = [0, 0, 1]\nradius_m = 0.1\n"
                                      "length_m = 1.0\n[b]\ntype = \"cylinder\"\nbase_m = [0, 0, 0]\naxis = [0, 0, 1]\n"
                                      "radius_m = 0.1\nlength_m = 1.0\nside = \"outer\"\n",
                                      "cyl.toml");
  walls::CylinderWall inner(scene.table("a"), false), outer(scene.table("b"), false);
  const std::int32_t lateral[1] = {walls::CylinderWall::lateral};
  WallContactPoint c[1];
  inner.contacts({0.095, 0, 0.5}, 0.01, lateral, c);
  EXPECT_NEAR(c[0].distance, 0.005, 1e-12);
  EXPECT_NEAR(c[0].normal.x, -1.0, 1e-12);
  EXPECT_TRUE(c[0].touching);
  outer.contacts({0, 0.104, 0.5}, 0.01, lateral, c);
  EXPECT_NEAR(c[0].distance, 0.004, 1e-12);
  EXPECT_NEAR(c[0].normal.y, 1.0, 1e-12);
  inner.contacts({0.095, 0, 1.2}, 0.01, lateral, c);  // beyond the end: no lateral contact
  EXPECT_FALSE(c[0].touching);
}

}  // namespace
}  // namespace kiln::particles::dem
