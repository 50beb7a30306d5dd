# Bridge tests: codec and checks (unit), conformance and faults with real processes (integration).
kiln_add_tests(bridge_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/message/header_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/message/bodies_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/message/inbound_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/message/schema_test.cpp
  LIBS kiln::bridge)
target_include_directories(bridge_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../src ${CMAKE_CURRENT_LIST_DIR})
