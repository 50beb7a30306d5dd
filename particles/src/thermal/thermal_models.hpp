#pragma once
// The thermal and moisture models a scene selects, built once. A family the scene leaves out is a
// null pointer: nothing is allocated or computed for it.
#include <memory>

#include "drying/drying_model.hpp"
#include "heat/transfer_correlation.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "kiln/scene/scene_file.hpp"
#include "ode/batch_integrator.hpp"
#include "thermal/material.hpp"

namespace kiln::particles {

struct ThermalModels {
  Material material;
  std::unique_ptr<TransferCorrelation> heat_transfer;  // [heat_transfer]; null: no gas-particle heat
  std::unique_ptr<TransferCorrelation> mass_transfer;  // [mass_transfer] or, by analogy, the heat one
  std::unique_ptr<DryingModel> drying;                 // [drying]; null: heating only, no moisture
  const VapourDiffusivityLaw* vapour_diffusivity = nullptr;
  std::unique_ptr<IntegratorFactory> integrator;       // [integrator]; default cvode, rtol 1e-6
  std::size_t batch_size = 32;                         // particles per integrator ([integrator] batch_size)

  static ThermalModels from_scene(const SceneFile& scene);
  /// What a coupled run exchanges for the models built: the [heat_transfer] heat and the drying model's.
  [[nodiscard]] bridge::FieldUse exchanged_fields() const;
};

}  // namespace kiln::particles
