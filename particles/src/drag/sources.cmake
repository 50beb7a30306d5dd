# Gas-particle drag laws (beta_i of F = beta_i (u_g - u_p)) and their registry; the correlations
# themselves are in common (kiln/correlations/drag.hpp), shared with the fluid's bed drag.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/drag_law.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
