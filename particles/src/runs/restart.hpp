#pragma once
// Restart files: the complete DEM state (particle arrays in slot order, neighbour and wall lists
// with their contact history, time, ids) plus named text records for the insertion random states
// and numeric records for the outlet books. A run restarted from such a file continues bit for bit
// as the original did, because the original rebuilds its lists right after writing it (see
// DemSystem::request_rebuild) and the restarted run rebuilds at the same step from the same state.
// The file also holds the lists' skin reference (positions at the last rebuild), so that a coupled
// run continued at a window boundary keeps its lists instead (DemSystem::restore with keep_lists)
// and continues as the uninterrupted run, without a restart point of its own.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dem/dem_system.hpp"
#include "kiln/io/hdf5.hpp"

namespace kiln::particles::dem {

struct RestartExtras {
  std::map<std::string, std::string> text;                 // e.g. "insertion_1" -> random state
  std::map<std::string, std::vector<double>> numbers;      // e.g. "outlet_1" -> totals
};

/// Writes to `file` through a temporary file, so a crash never leaves half a restart.
void write_restart(const std::filesystem::path& file, const DemSystem::State& state, const RestartExtras& extras);
DemSystem::State read_restart(const std::filesystem::path& file, RestartExtras& extras);
/// The same content in a group of another file (a coupled run's particles_restart.h5).
void write_state(const h5::Group& root, const DemSystem::State& state, const RestartExtras& extras);
DemSystem::State read_state(const h5::Group& root, RestartExtras& extras);

struct DemScene;
/// The scene's own books beside the DEM state: the inserters' random states and the outlet totals.
RestartExtras scene_extras(const DemScene& d);
void apply_scene_extras(DemScene& d, const RestartExtras& x);

}  // namespace kiln::particles::dem
