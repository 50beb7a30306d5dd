# Contact conduction ([contact_heat] model = ...).
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/conduction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gas_gap.cpp
  ${CMAKE_CURRENT_LIST_DIR}/static_bed.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
