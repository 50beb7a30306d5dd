# Standalone run modes of kiln-particles and the model catalogue.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/run_modes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_catalogue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/prescribed_gas_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_run.cpp)
