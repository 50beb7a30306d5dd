# Bridge tests: codec and checks (unit), conformance and faults with real processes (integration).
set(BRIDGE_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})

# The toy exchange and the peers the conformance suite runs as processes.
add_library(bridge_toy STATIC ${BRIDGE_TEST_DIR}/peers/toy_exchange.cpp)
target_include_directories(bridge_toy PUBLIC ${BRIDGE_TEST_DIR})
target_link_libraries(bridge_toy PUBLIC kiln::bridge kiln::bridge_trace PRIVATE kiln_warnings)
foreach(peer toy_fluid toy_controller)
  add_executable(bridge_${peer} ${BRIDGE_TEST_DIR}/peers/${peer}.cpp)
  target_link_libraries(bridge_${peer} PRIVATE bridge_toy CLI11::CLI11 kiln_warnings)
endforeach()
add_executable(bridge_toy_fluid_c ${BRIDGE_TEST_DIR}/peers/toy_fluid_c.c)
target_link_libraries(bridge_toy_fluid_c PRIVATE kiln::bridge_shared)
set_target_properties(bridge_toy_fluid_c PROPERTIES C_STANDARD 11)
target_compile_options(bridge_toy_fluid_c PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${KILN_WERROR}>:-Werror>)

kiln_add_tests(bridge_tests
  SOURCES
    ${BRIDGE_TEST_DIR}/message/header_test.cpp
    ${BRIDGE_TEST_DIR}/message/packed_test.cpp
    ${BRIDGE_TEST_DIR}/message/bodies_test.cpp
    ${BRIDGE_TEST_DIR}/message/inbound_test.cpp
    ${BRIDGE_TEST_DIR}/message/schema_test.cpp
    ${BRIDGE_TEST_DIR}/message/catalogue_test.cpp
    ${BRIDGE_TEST_DIR}/fuzz/fuzz_decoder.cpp
    ${BRIDGE_TEST_DIR}/fuzz/fuzz_corpus_test.cpp
  LIBS kiln::bridge)
target_include_directories(bridge_tests PRIVATE ${BRIDGE_TEST_DIR}/../src ${BRIDGE_TEST_DIR})
target_compile_definitions(bridge_tests PRIVATE KILN_BRIDGE_FUZZ_CORPUS="${BRIDGE_TEST_DIR}/fuzz/corpus"
  KILN_BRIDGE_SOURCE_DIR="${BRIDGE_TEST_DIR}/..")

# PROTOCOL.md's field table and the Python client's catalogue.json against the C++ catalogue.
add_test(NAME bridge.catalogue.copies
         COMMAND /usr/bin/python3 ${BRIDGE_TEST_DIR}/message/check_catalogue_tables.py
                 $<TARGET_FILE:kiln-bridge-catalogue> ${BRIDGE_TEST_DIR}/..)

# Real processes over real sockets: conformance, faults, record/replay.
kiln_add_tests(bridge_process_tests
  SOURCES
    ${BRIDGE_TEST_DIR}/conformance/conformance_test.cpp
    ${BRIDGE_TEST_DIR}/conformance/curve_test.cpp
    ${BRIDGE_TEST_DIR}/conformance/in_process_test.cpp
    ${BRIDGE_TEST_DIR}/faults/faults_test.cpp
    ${BRIDGE_TEST_DIR}/trace/replay_test.cpp
  LIBS bridge_toy cppzmq
  LABELS integration)
target_include_directories(bridge_process_tests PRIVATE ${BRIDGE_TEST_DIR}/../src ${BRIDGE_TEST_DIR})
target_compile_definitions(bridge_process_tests PRIVATE
  KILN_BRIDGE_TOY_FLUID="$<TARGET_FILE:bridge_toy_fluid>"
  KILN_BRIDGE_TOY_FLUID_C="$<TARGET_FILE:bridge_toy_fluid_c>"
  KILN_BRIDGE_TOY_CONTROLLER="$<TARGET_FILE:bridge_toy_controller>"
  KILN_BRIDGE_REPLAY="$<TARGET_FILE:kiln-bridge-replay>"
  KILN_BRIDGE_SOURCE_DIR="${BRIDGE_TEST_DIR}/..")
add_dependencies(bridge_process_tests bridge_toy_fluid bridge_toy_fluid_c bridge_toy_controller kiln-bridge-replay)

# The C API as an embedded library (its own executable: it interposes mallopt).
kiln_add_tests(bridge_c_api_tests
  SOURCES ${BRIDGE_TEST_DIR}/c_api/c_api_test.cpp
  LIBS kiln::bridge ${CMAKE_DL_LIBS}
  LABELS integration)
target_include_directories(bridge_c_api_tests PRIVATE ${BRIDGE_TEST_DIR})

# Install into a temporary prefix and build the C, plug-in and Fortran adapters of examples/ from
# outside, each run coupled with kiln-particles (needs gfortran, pkg-config). Not in the sanitizer
# build: its libkiln_bridge.so needs the ASan runtime loaded first, which an outside program is not.
if(NOT KILN_SANITIZE)
  add_test(NAME bridge.outside_adapters
           COMMAND /usr/bin/python3 ${BRIDGE_TEST_DIR}/embedding/test_outside_adapters.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(bridge.outside_adapters PROPERTIES LABELS integration TIMEOUT 900)
endif()
