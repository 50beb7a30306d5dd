# The run layer of kiln-particles: the scene built into a DEM system (dem_scene), the run modes
# (particle batch, prescribed gas, DEM, coupled), their inputs, outputs, restarts and the model catalogue.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/dem_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/restart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_modes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_output.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_catalogue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/prescribed_gas.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particle_batch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thermal_ledger.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drying_summary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drying_output.cpp
  ${CMAKE_CURRENT_LIST_DIR}/prescribed_gas_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_step_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coupled_particles.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coupled_books.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coupled_restart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coupled_run.cpp)
