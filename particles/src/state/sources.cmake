# Particle state shared by the particle-side components (property distributions).
target_sources(kiln_particles PRIVATE ${CMAKE_CURRENT_LIST_DIR}/distribution.cpp)
