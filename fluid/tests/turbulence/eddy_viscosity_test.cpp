// The constant eddy viscosity closure: mu_eff = mu + mu_t cell by cell, the Reynolds-analogy numbers
// it carries (Pr_t = 0.85 and Sc_t = 0.7 by default). In the solver: turbulent_diffusion_test.cpp.
#include <gtest/gtest.h>

#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "equations/flow_state.hpp"
#include "turbulence/turbulence_model.hpp"

namespace kiln::fluid {
namespace {

ConstantEddyViscosity closure(const std::string& keys) {
  return ConstantEddyViscosity(SceneFile::parse("[turbulence]\n" + keys, "turbulence_test.toml").table("turbulence"));
}

TEST(ConstantEddyViscosity, AddsItsViscosityToEveryCellsMolecularOne) {
  const auto model = closure("eddy_viscosity_Pa_s = 2e-3\n");
  std::vector<double> mu_eff{1.8e-5, 2.5e-5, 3.0e-5};
  const auto molecular = mu_eff;
  model.add_eddy_viscosity(FlowState{}, mu_eff);
  for (std::size_t c = 0; c < mu_eff.size(); ++c) EXPECT_DOUBLE_EQ(mu_eff[c], molecular[c] + 2e-3);
  EXPECT_DOUBLE_EQ(model.turbulent_prandtl(), 0.85);
  EXPECT_DOUBLE_EQ(model.turbulent_schmidt(), 0.7);
}

TEST(ConstantEddyViscosity, ReadsItsPrandtlAndSchmidtNumbersAndRefusesANegativeViscosity) {
  const auto model = closure("eddy_viscosity_Pa_s = 0.0\nturbulent_prandtl = 0.9\nturbulent_schmidt = 1.0\n");
  EXPECT_DOUBLE_EQ(model.turbulent_prandtl(), 0.9);
  EXPECT_DOUBLE_EQ(model.turbulent_schmidt(), 1.0);
  std::vector<double> mu_eff{1.8e-5};
  model.add_eddy_viscosity(FlowState{}, mu_eff);
  EXPECT_DOUBLE_EQ(mu_eff[0], 1.8e-5);  // zero eddy viscosity: laminar
  EXPECT_THROW((void)closure("eddy_viscosity_Pa_s = -1e-3\n"), SceneError);
  EXPECT_THROW((void)closure("eddy_viscosity_Pa_s = 1e-3\nturbulent_prandtl = 0.0\n"), SceneError);
  EXPECT_THROW((void)closure("turbulent_prandtl = 0.85\n"), SceneError);  // the viscosity is required
}

}  // namespace
}  // namespace kiln::fluid
