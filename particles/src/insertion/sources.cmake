# Particle insertion ([[insertion]] type = pack | inlet).
target_sources(kiln_particles PRIVATE ${CMAKE_CURRENT_LIST_DIR}/insertion.cpp)
