# The bridge, in three libraries (bridge/README.md, "Libraries"):
#  - kiln_bridge: the coupling protocol (PROTOCOL.md) over ZeroMQ with the C++ API
#    (include/kiln/bridge/) and the C API (include/kiln/bridge.h). Needs only libzmq and the C++
#    runtime, so other codes can embed it: built as libkiln_bridge.so (kiln_bridge_shared, with a
#    soname and only kiln's symbols exported) and as a PIC static library (kiln_bridge), installed
#    with headers, a pkg-config file and a CMake package (find_package(kiln_bridge)).
#  - kiln_bridge_trace: record (HDF5) and replay of sessions (PROTOCOL.md section 10).
#  - kiln_bridge_scene: the scene's [coupling] table and the solver processes' exit statuses, for
#    kiln's own solvers (needs kiln_common).
# Knows neither solver.
include(GNUInstallDirs)
set(KILN_BRIDGE_SOVERSION 0)

add_library(kiln_bridge_objects OBJECT
  src/log/log.cpp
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
  src/session/settings_file.cpp
  src/c_api/bridge_c.cpp
  src/c_api/ledger_c.cpp)
target_include_directories(kiln_bridge_objects
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# fmt as headers only: the library must not need libfmt at run time.
target_link_libraries(kiln_bridge_objects PRIVATE cppzmq fmt::fmt-header-only Threads::Threads kiln_warnings)
set_target_properties(kiln_bridge_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(kiln_bridge STATIC $<TARGET_OBJECTS:kiln_bridge_objects>)
add_library(kiln::bridge ALIAS kiln_bridge)
add_library(kiln_bridge_shared SHARED $<TARGET_OBJECTS:kiln_bridge_objects>)
add_library(kiln::bridge_shared ALIAS kiln_bridge_shared)
set_target_properties(kiln_bridge_shared PROPERTIES OUTPUT_NAME kiln_bridge VERSION ${PROJECT_VERSION}
                      SOVERSION ${KILN_BRIDGE_SOVERSION})
# Both libraries from the same objects; consumers see the public headers only.
foreach(lib kiln_bridge kiln_bridge_shared)
  target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${lib} PRIVATE cppzmq Threads::Threads)
endforeach()
# Export the C API and kiln::bridge's C++ API only (the header-only fmt inside stays private).
target_link_options(kiln_bridge_shared PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/c_api/exports.map" "LINKER:--no-undefined")
set_target_properties(kiln_bridge_shared PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/c_api/exports.map)

add_library(kiln_bridge_trace STATIC src/trace/recorder.cpp src/trace/reader.cpp src/trace/replay.cpp)
add_library(kiln::bridge_trace ALIAS kiln_bridge_trace)
target_include_directories(kiln_bridge_trace PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kiln_bridge_trace PUBLIC kiln::bridge PRIVATE kiln::common cppzmq kiln_warnings)

add_library(kiln_bridge_scene STATIC scene/scene_settings.cpp)
add_library(kiln::bridge_scene ALIAS kiln_bridge_scene)
target_include_directories(kiln_bridge_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kiln_bridge_scene PUBLIC kiln::bridge kiln::common PRIVATE kiln::bridge_trace kiln_warnings)

add_executable(kiln-bridge-replay tools/replay_main.cpp)
target_link_libraries(kiln-bridge-replay PRIVATE kiln::bridge_trace kiln::common CLI11::CLI11 kiln_warnings)
add_executable(kiln-bridge-catalogue tools/catalogue_main.cpp)
target_link_libraries(kiln-bridge-catalogue PRIVATE kiln::bridge fmt::fmt kiln_warnings)
add_executable(kiln-bridge-keygen tools/keygen_main.cpp)
target_link_libraries(kiln-bridge-keygen PRIVATE cppzmq kiln_warnings)

include(install.cmake)

if(KILN_BUILD_TESTS)
  include(tests/tests.cmake)
endif()
