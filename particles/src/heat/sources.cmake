# Gas-particle heat and mass transfer correlations (Nu and, by analogy, Sh): the registry; the
# correlations themselves are in common (kiln/correlations/heat_transfer.hpp).
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
