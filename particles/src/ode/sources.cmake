# ODE integrators for particle batches (CVODE with a block solver, fixed-step Euler methods).
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/block_solver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cvode_integrator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fixed_step.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
