#pragma once
// The per-cell fields the particle side sends to the gas (window averages, compact cell order,
// vectors interleaved x, y, z per cell): the bridge catalogue's particles_to_fluid fields, one span
// per field id (kiln/bridge/fields.hpp), so this list cannot differ from the catalogue's.
#include "kiln/bridge/fields.hpp"

namespace kiln::fluid {

/// One span per source field; an empty span means "zero" (for solid_volume_fraction: "unchanged").
using ParticleSources = bridge::SourceViews;

}  // namespace kiln::fluid
