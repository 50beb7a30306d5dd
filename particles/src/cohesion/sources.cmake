# Cohesion (liquid bridges, [cohesion] model = ...): the laws in liquid_bridge.hpp, one row each in registry.cpp.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cohesion_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/registry.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
