#pragma once
// The two locator kinds behind make_locator (cell_locator.hpp).
#include "coupling/cell_locator.hpp"

namespace kiln::particles::coupling {

std::unique_ptr<CellLocator> make_block_locator(const bridge::CartesianBlock& block);
std::unique_ptr<CellLocator> make_cloud_locator(const bridge::CellCloud& cloud, const LocatorSettings& settings);

}  // namespace kiln::particles::coupling
