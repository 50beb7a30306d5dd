# kiln_common: what every process shares and nothing solver-specific: scene files, the model
# registry template, units, water and air properties, HDF5 helpers and logging.
add_library(kiln_common STATIC
  src/scene/scene_error.cpp
  src/scene/range.cpp
  src/scene/params.cpp
  src/scene/scene_file.cpp
  src/scene/suggest.cpp
  src/scene/humidity.cpp
  src/scene/vectors.cpp
  src/properties/water.cpp
  src/properties/air.cpp
  src/properties/humid_air.cpp
  src/properties/vapour_diffusivity.cpp
  src/correlations/drag.cpp
  src/correlations/heat_transfer.cpp
  src/io/hdf5.cpp
  src/io/csv_writer.cpp
  src/io/restart_io.cpp
  src/io/output_error.cpp
  src/io/text_file.cpp
  src/io/text_numbers.cpp
  src/io/run_folder.cpp
  src/log/logging.cpp
  src/log/progress.cpp
  src/log/stop_request.cpp)
add_library(kiln::common ALIAS kiln_common)
target_include_directories(kiln_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kiln_common PUBLIC toml11::toml11 fmt::fmt spdlog::spdlog kiln::hdf5 PRIVATE kiln_warnings)
target_compile_definitions(kiln_common PUBLIC KILN_VERSION="${PROJECT_VERSION}")

if(KILN_BUILD_TESTS)
  # What the tests of every component share (kiln_add_tests links it): child processes with bounded
  # waits, temporary folders, the message of a refused scene.
  add_library(kiln_test_support STATIC tests/support/kiln/testing/process.cpp)
  add_library(kiln::test_support ALIAS kiln_test_support)
  target_include_directories(kiln_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/support)
  target_link_libraries(kiln_test_support PUBLIC kiln::common GTest::gtest PRIVATE kiln_warnings)

  kiln_add_tests(common_tests
    SOURCES
      tests/scene/params_test.cpp
      tests/properties/water_test.cpp
      tests/properties/air_test.cpp
      tests/properties/humid_air_test.cpp
      tests/correlations/drag_test.cpp
      tests/correlations/heat_transfer_test.cpp
      tests/io/hdf5_test.cpp
      tests/io/restart_io_test.cpp
      tests/io/output_test.cpp
      tests/log/phase_clock_test.cpp
    LIBS kiln::common)
  target_include_directories(common_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tests)
endif()
