#pragma once
// [prescribed_gas]: a uniform gas around every particle, constant or following a schedule
// ([[prescribed_gas.schedule]] rows, linear in time between rows, constant after the last).
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "thermal/gas_sample.hpp"

namespace kiln::particles {

class PrescribedGas {
 public:
  static PrescribedGas from_scene(const SceneFile& scene);
  /// The gas at time t [s].
  [[nodiscard]] GasSample at(double t_s) const;

 private:
  struct Row {
    double time_s;
    GasSample gas;
  };
  std::vector<Row> rows_;  // sorted by time, at least one
};

}  // namespace kiln::particles
