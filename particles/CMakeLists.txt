# kiln_particles: everything the particle process computes (DEM, per-particle heat and moisture,
# coupling to cells). kiln-particles is a thin executable on top of it.
#
# Each source area lists its own files in <area>/sources.cmake (and its tests in
# tests/<area>/tests.cmake), so adding a model touches only its own area.
add_library(kiln_particles STATIC)
add_library(kiln::particles ALIAS kiln_particles)
target_include_directories(kiln_particles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kiln_particles
  PUBLIC kiln::common kiln::bridge_scene Eigen3::Eigen OpenMP::OpenMP_CXX
         SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::generic_shared
  PRIVATE kiln_warnings)

set(PARTICLES_TEST_SOURCES "")
file(GLOB area_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/sources.cmake)
foreach(fragment IN LISTS area_fragments)
  include(${fragment})
endforeach()

add_executable(kiln-particles app/main.cpp)
target_link_libraries(kiln-particles PRIVATE kiln::particles CLI11::CLI11 kiln_warnings)

if(KILN_BUILD_TESTS)
  file(GLOB test_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*/tests.cmake)
  foreach(fragment IN LISTS test_fragments)
    include(${fragment})
  endforeach()
  if(PARTICLES_TEST_SOURCES)
    kiln_add_tests(particles_tests SOURCES ${PARTICLES_TEST_SOURCES} LIBS kiln::particles)
    target_include_directories(particles_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_compile_definitions(particles_tests PRIVATE KILN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # Minutes and gigabytes: label slow (the books of ten million beads).
    kiln_add_tests(particles_slow_tests SOURCES tests/runs/ledger_scale_slow_test.cpp
                   tests/contact_heat/gas_gap_slow_test.cpp LIBS kiln::particles LABELS slow)
    target_include_directories(particles_slow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_compile_definitions(particles_slow_tests PRIVATE KILN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
