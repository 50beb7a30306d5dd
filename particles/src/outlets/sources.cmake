# Outlets ([[outlets]]): remove particles and book what leaves.
target_sources(kiln_particles PRIVATE ${CMAKE_CURRENT_LIST_DIR}/outlet.cpp)
