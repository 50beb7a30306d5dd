#pragma once
// Prescribed porosity and sources for standalone runs ([fluid.prescribed]): uniform values, regions
// (boxes, cylinders) that override them, and an optional HDF5 file whose datasets, named by the
// canonical field names, override both. Compact cell order, vectors interleaved.
#include <filesystem>
#include <memory>
#include <vector>

#include "grid/grid.hpp"
#include "sources/drag_model.hpp"
#include "sources/particle_sources.hpp"

namespace kiln::fluid {

struct PrescribedSources {
  bridge::PerField<ParticleSources::direction, std::vector<double>> fields;  // one array per source field
  std::unique_ptr<BedDrag> bed_drag;  // null: drag_coefficient as given
  [[nodiscard]] ParticleSources view() const {
    ParticleSources v;
    for (const auto f : ParticleSources::ids()) v[f] = fields[f];
    return v;
  }
};

/// Reads [fluid.prescribed] (absent: all zero, porosity 1). Relative file names are taken from
/// `scene_dir`.
PrescribedSources read_prescribed(const Params& fluid, const Grid& grid, const std::filesystem::path& scene_dir);

}  // namespace kiln::fluid
