# kiln_bridge: the coupling protocol (PROTOCOL.md) over ZeroMQ: C++ API (include/kiln/bridge/),
# C API (include/kiln/bridge.h), trace record/replay. Knows neither solver.
add_library(kiln_bridge STATIC
  src/message/error.cpp
  src/message/fields.cpp
  src/message/cells.cpp
  src/message/wire.cpp
  src/message/header.cpp
  src/message/packed.cpp
  src/message/bodies.cpp
  src/message/inbound.cpp
  src/message/schema.cpp
  src/connection/endpoint.cpp
  src/connection/link.cpp
  src/connection/link_sockets.cpp
  src/connection/link_send.cpp
  src/connection/link_receive.cpp
  src/connection/link_liveness.cpp
  src/session/buffer_pool.cpp
  src/session/data.cpp
  src/session/peer_info.cpp
  src/session/session_core.cpp
  src/session/controller.cpp
  src/session/fluid_peer.cpp
  src/trace/recorder.cpp
  src/trace/reader.cpp
  src/trace/replay.cpp
  src/scene/scene_settings.cpp
  src/c_api/bridge_c.cpp)
add_library(kiln::bridge ALIAS kiln_bridge)
target_include_directories(kiln_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kiln_bridge PUBLIC kiln::common PRIVATE cppzmq Threads::Threads kiln_warnings)
set_target_properties(kiln_bridge PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(kiln-bridge-replay tools/replay_main.cpp)
target_link_libraries(kiln-bridge-replay PRIVATE kiln::bridge CLI11::CLI11 kiln_warnings)
add_executable(kiln-bridge-catalogue tools/catalogue_main.cpp)
target_link_libraries(kiln-bridge-catalogue PRIVATE kiln::bridge fmt::fmt kiln_warnings)
add_executable(kiln-bridge-keygen tools/keygen_main.cpp)
target_link_libraries(kiln-bridge-keygen PRIVATE cppzmq kiln_warnings)

if(KILN_BUILD_TESTS)
  include(tests/tests.cmake)
endif()
