// Drag laws against their limits (Stokes, Newton), Ergun's fixed-bed pressure drop, published
// drag-curve values and the continuity (or the documented jump) of their switches.
#include <gtest/gtest.h>

#include <cmath>

#include "drag/drag_law.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles {
namespace {

constexpr double pi = 3.14159265358979323846;
// Air near 20 C and the NETL nylon beads of the rocky seed (Table 3).
constexpr double rho = 1.2, mu = 1.9e-5, d = 3.256e-3;

DragSample at_reynolds(double re, double eps = 1.0) { return {d, re * mu / (rho * d), rho, mu, eps}; }

std::unique_ptr<DragLaw> law(const std::string& toml) {
  const auto scene = SceneFile::parse("[drag]\n" + toml + "\n");
  return select<DragLaw>(drag_laws(), "drag", scene.table("drag"));
}

double cd(const DragLaw& l, double re, double eps = 1.0) {
  // Invert beta = Cd (pi d^2 / 4) rho |w| / 2 (Li-Mason eq. 4).
  const auto s = at_reynolds(re, eps);
  return l.coefficient(s) / (pi / 8 * d * d * rho * s.slip_speed_m_per_s);
}

TEST(DragLaws, StokesLimitIsThreePiMuD) {
  const double stokes = 3 * pi * mu * d;  // Stokes 1851
  for (const char* model : {"model = \"schiller_naumann\"", "model = \"morsi_alexander\"", "model = \"ganser\"",
                            "model = \"wen_yu\"", "model = \"gidaspow\""}) {
    const auto l = law(model);
    EXPECT_NEAR(l->coefficient(at_reynolds(0.0)) / stokes, 1.0, 1e-12) << model << " at rest";
    EXPECT_NEAR(l->coefficient(at_reynolds(1e-9)) / stokes, 1.0, 1e-6) << model << " at Re = 1e-9";
  }
  // The Huilin-Gidaspow blend keeps a weight psi(1) = arctan(-52.5)/pi + 1/2 = 0.00606 on Ergun, whose
  // viscous term vanishes at eps = 1: (1 - psi) Stokes.
  const double psi1 = std::atan(-52.5) / pi + 0.5;
  EXPECT_NEAR(law("model = \"huilin_gidaspow\"")->coefficient(at_reynolds(0.0)) / stokes, 1.0 - psi1, 1e-12);
  // Dallavalle's Cd = (0.63 + 4.8/sqrt(Re))^2 -> 23.04/Re (Di Felice eq. 3): 0.96 of Stokes.
  EXPECT_NEAR(law("model = \"di_felice\"")->coefficient(at_reynolds(0.0)) / stokes, 23.04 / 24.0, 1e-12);
}

TEST(DragLaws, NewtonRegimeCdApproachesPointFourFour) {
  const auto sn = law("model = \"schiller_naumann\"");
  for (double re : {2e3, 1e4, 1e5}) EXPECT_DOUBLE_EQ(cd(*sn, re), 0.44) << re;  // Li-Mason eq. 5, regime (i)
  EXPECT_DOUBLE_EQ(cd(*law("model = \"wen_yu\""), 5e4), 0.44);
  // Ganser eq. 22 for a sphere tends to 0.4305 (its Newton constant) as Re -> infinity.
  EXPECT_NEAR(cd(*law("model = \"ganser\""), 1e12), 0.4305, 1e-3);
  // Morsi-Alexander's last band, Re = 5e4: 0.5191 - 1662.5/Re + 5.4167e6/Re^2.
  EXPECT_NEAR(cd(*law("model = \"morsi_alexander\""), 5e4), 0.5191 - 1662.5 / 5e4 + 5.4167e6 / 2.5e9, 1e-12);
}

TEST(DragLaws, SingleSphereLawsFollowTheStandardDragCurve) {
  // Clift, Grace & Weber (1978), Bubbles, Drops and Particles, Table 5.2 (standard drag curve):
  // Re = 10: 4.26, Re = 100: 1.088, Re = 1000: 0.471.
  const double re[] = {10, 100, 1000}, standard[] = {4.26, 1.088, 0.471};
  for (const char* model : {"model = \"schiller_naumann\"", "model = \"morsi_alexander\""}) {
    const auto l = law(model);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(cd(*l, re[k]) / standard[k], 1.0, 0.07) << model << " Re " << re[k];
  }
  // Morsi-Alexander's bands meet to within 3 % (their Table 1 was fitted band by band).
  for (double edge : {0.1, 1.0, 10.0, 100.0, 1000.0, 5000.0, 10000.0})
    EXPECT_NEAR(drag::morsi_alexander_cd_re(edge * (1 + 1e-12)) / drag::morsi_alexander_cd_re(edge * (1 - 1e-12)), 1.0, 0.03) << edge;
}

TEST(DragLaws, GanserShapeFactors) {
  EXPECT_DOUBLE_EQ(drag::ganser_shape(1.0).stokes_factor, 1.0);
  EXPECT_DOUBLE_EQ(drag::ganser_shape(1.0).newton_factor, 1.0);
  // A cube (sphericity 0.806) has the Stokes dynamic shape factor 1.08
  // (Hinds 1999, Aerosol Technology, Table 3.2): K1 = 1/1.08.
  const double phi_cube = std::cbrt(pi) * std::cbrt(36.0) / 6.0;  // pi^1/3 (6 V)^2/3 / A with V = 1, A = 6
  EXPECT_NEAR(phi_cube, 0.806, 1e-3);
  EXPECT_NEAR(drag::ganser_shape(phi_cube).stokes_factor, 1.0 / 1.08, 0.01);
  // Stokes regime of a non-sphere: Cd Re -> 24 / K1, so beta -> 3 pi mu d / K1.
  const auto cube = law("model = \"ganser\"\nsphericity = 0.806");
  EXPECT_NEAR(cube->coefficient(at_reynolds(0.0)), 3 * pi * mu * d / drag::ganser_shape(0.806).stokes_factor, 1e-15);
  // Less spherical means more drag at every Re.
  for (double re : {0.1, 10.0, 1e3}) EXPECT_GT(cd(*cube, re), cd(*law("model = \"ganser\""), re)) << re;
}

double ergun_pressure_gradient(double eps, double superficial_m_per_s) {
  // Ergun (1952): dp/L = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d).
  const double U = superficial_m_per_s, e3 = eps * eps * eps;
  return 150 * mu * (1 - eps) * (1 - eps) * U / (e3 * d * d) + 1.75 * rho * (1 - eps) * U * U / (e3 * d);
}

// A fixed bed with eps gas fraction: n = (1 - eps)/V_p particles per m3, interstitial u_g = U/eps; the
// gas momentum balance of model A (drag_law.hpp) is eps dp/L = n beta u_g.
double bed_pressure_gradient(const DragLaw& l, double eps, double U) {
  const double vp = pi * d * d * d / 6, ug = U / eps;
  return (1 - eps) / vp * l.coefficient({d, ug, rho, mu, eps}) * ug / eps;
}

TEST(DragLaws, FixedBedPressureDropIsErgun) {
  const auto gidaspow = law("model = \"gidaspow\"");
  const auto blend = law("model = \"huilin_gidaspow\"");
  const auto rz = law("model = \"richardson_zaki\"");
  for (double U : {0.05, 0.5, 2.18}) {  // 2.18 m/s: the NETL bed's superficial velocity
    for (double eps : {0.35, 0.4, 0.45, 0.6})
      EXPECT_NEAR(bed_pressure_gradient(*gidaspow, eps, U) / ergun_pressure_gradient(eps, U), 1.0, 1e-12) << eps << " " << U;
    // The blend weight on Ergun is arctan(262.5 * 0.4)/pi + 1/2 = 0.997 at eps = 0.4.
    EXPECT_NEAR(bed_pressure_gradient(*blend, 0.4, U) / ergun_pressure_gradient(0.4, U), 1.0, 0.01) << U;
    // Gibilaro's equation, from which Li-Mason eq. 7 takes its exponent, is Ergun's at eps = 0.4.
    EXPECT_NEAR(bed_pressure_gradient(*rz, 0.4, U) / ergun_pressure_gradient(0.4, U), 1.0, 1e-12) << U;
  }
}

TEST(DragLaws, RichardsonZakiExponentReproducesItsCorrelation) {
  // Eq. 6 with the exponent of eq. 7 computed on its own: Cd_s eps^-n, Cd_s from eq. 5.
  for (double eps : {0.45, 0.7, 0.95})
    for (double re : {0.5, 20.0, 800.0}) {
      const double n = drag::richardson_zaki_exponent(eps, re);
      const double cd_eq6 = drag::schiller_naumann_cd_re(re) / re * std::pow(eps, -n);
      EXPECT_NEAR(drag::richardson_zaki_cd_re(eps, re) / re / cd_eq6, 1.0, 1e-12) << eps << " " << re;
      // Gibilaro et al. (1985): bed pressure gradient ~ eps^-4.8, i.e. Cd ~ eps^-2.8 at fixed eps Re.
      const double x = eps * re;
      EXPECT_NEAR(drag::richardson_zaki_cd_re(eps, re) / re / (drag::richardson_zaki_cd_re(1.0, x) / x), std::pow(eps, -2.8),
                  1e-12 * std::pow(eps, -2.8));
    }
  // Gibilaro's single sphere: Cd = 4/3 (17.3/Re + 0.336) at eps = 1.
  EXPECT_NEAR(drag::richardson_zaki_cd_re(1.0, 50.0) / 50.0, 4.0 / 3.0 * (17.3 / 50.0 + 0.336), 0.004);
}

TEST(DragLaws, DiFeliceVoidageFunction) {
  EXPECT_DOUBLE_EQ(drag::di_felice_exponent(std::pow(10.0, 1.5)), 3.7 - 0.65);  // eq. 8 at its minimum
  EXPECT_NEAR(drag::di_felice_exponent(1e-6), 3.7, 1e-6);
  EXPECT_NEAR(drag::di_felice_exponent(1e9), 3.7, 1e-6);
  // Di Felice's force F = Cd(x) pi d^2/8 rho eps^2 w^2 eps^-chi (x = eps Re); model-A drag = eps F.
  const auto df = law("model = \"di_felice\"");
  for (double eps : {0.4, 0.7, 1.0}) {
    const auto s = at_reynolds(40.0, eps);
    const double x = 40.0 * eps, w = s.slip_speed_m_per_s;
    const double cd_dallavalle = std::pow(0.63 + 4.8 / std::sqrt(x), 2);
    const double force = cd_dallavalle * pi * d * d / 8 * rho * eps * eps * w * w * std::pow(eps, -drag::di_felice_exponent(x));
    EXPECT_NEAR(df->coefficient(s) * w / (eps * force), 1.0, 1e-12) << eps;
  }
}

TEST(DragLaws, SwitchesAreWhereTheyShouldBe) {
  // Wen-Yu's Cd switch at eps Re = 1000 is continuous to 0.5 % (24/1000 (1 + 0.15 1000^0.687) = 0.438).
  EXPECT_NEAR(drag::wen_yu_cd_re(1000 * (1 - 1e-12)) / drag::wen_yu_cd_re(1000 * (1 + 1e-12)), 1.0, 0.005);
  // Gidaspow switches from Ergun to Wen-Yu exactly at eps = 0.8, with a jump; the blend has none.
  const auto gidaspow = law("model = \"gidaspow\"");
  const auto blend = law("model = \"huilin_gidaspow\"");
  for (double re : {1.0, 100.0}) {
    auto at = [&](const DragLaw& l, double eps) { return l.coefficient(at_reynolds(re, eps)); };
    EXPECT_DOUBLE_EQ(at(*gidaspow, 0.8 - 1e-9), drag::ergun_beta(0.8 - 1e-9, re, mu, d));
    EXPECT_DOUBLE_EQ(at(*gidaspow, 0.8), drag::wen_yu_beta(0.8, re, mu, d));
    EXPECT_GT(std::abs(at(*gidaspow, 0.8 - 1e-9) / at(*gidaspow, 0.8) - 1.0), 0.05) << re;  // the known jump
    EXPECT_NEAR(at(*blend, 0.8 - 1e-9) / at(*blend, 0.8 + 1e-9), 1.0, 1e-6) << re;
    // Smooth: its slope over [0.7, 0.9] stays bounded by the Ergun-Wen-Yu difference times 262.5/pi.
    double worst = 0;
    for (double eps = 0.7; eps < 0.9; eps += 1e-4)
      worst = std::max(worst, std::abs(at(*blend, eps + 1e-4) - at(*blend, eps)) / 1e-4);
    const double gap = std::abs(drag::ergun_beta(0.8, re, mu, d) - drag::wen_yu_beta(0.8, re, mu, d));
    EXPECT_LT(worst, 1.2 * 262.5 / pi * gap + 10 * at(*blend, 0.8)) << re;
    EXPECT_NEAR(drag::huilin_gidaspow_ergun_weight(0.8), 0.5, 1e-15);
  }
}

TEST(DragLaws, PressureGradientForceIsMinusVolumeTimesGradient) {
  // Hydrostatic air, grad p = -rho g: the force is the buoyancy rho g V_p upwards (Archimedes).
  const double vp = pi * d * d * d / 6;
  EXPECT_DOUBLE_EQ(pressure_gradient_force(vp, -rho * 9.81), rho * 9.81 * vp);
}

TEST(DragRegistry, EveryRowBuildsFromItsExampleAndCitesItsSource) {
  for (const auto& row : drag_laws()) {
    const auto l = law(std::string(row.example));
    ASSERT_NE(l, nullptr) << row.name;
    EXPECT_FALSE(row.reference.empty()) << row.name;
    for (double eps : {0.4, 0.9, 1.0})
      for (double re : {0.0, 1.0, 1e4}) {
        const double beta = l->coefficient(at_reynolds(re, eps));
        EXPECT_TRUE(std::isfinite(beta) && beta > 0) << row.name << " eps " << eps << " Re " << re;
      }
    // The batch call equals the single one.
    std::vector<DragSample> s{at_reynolds(3.0, 0.5), at_reynolds(300.0, 0.95)};
    std::vector<double> beta(2);
    l->coefficients(s, beta);
    EXPECT_EQ(beta[1], l->coefficient(s[1])) << row.name;
  }
}

}  // namespace
}  // namespace kiln::particles
