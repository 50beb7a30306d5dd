# `cmake --install build --prefix P` puts the embeddable bridge under P (bridge/README.md, "Building
# an adapter outside kiln"): lib/libkiln_bridge.so.0 (+ the PIC static libkiln_bridge.a),
# include/kiln/bridge.h and include/kiln/bridge/*.hpp, lib/pkgconfig/kiln_bridge.pc and
# lib/cmake/kiln_bridge (find_package(kiln_bridge) gives kiln_bridge::kiln_bridge, the shared one).
include(CMakePackageConfigHelpers)

set(KILN_BRIDGE_PUBLIC_HEADERS cells.hpp controller.hpp data.hpp error.hpp fields.hpp fluid_peer.hpp log.hpp
    settings.hpp settings_file.hpp trace_sink.hpp)
list(TRANSFORM KILN_BRIDGE_PUBLIC_HEADERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/include/kiln/bridge/)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/include/kiln/bridge.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kiln
        COMPONENT bridge)
install(FILES ${KILN_BRIDGE_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kiln/bridge COMPONENT bridge)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fortran/kiln_bridge.f90)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/fortran/kiln_bridge.f90 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kiln
          COMPONENT bridge)
endif()

install(TARGETS kiln_bridge_shared EXPORT kiln_bridge_targets COMPONENT bridge
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT bridge)
install(TARGETS kiln_bridge ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT bridge)

set(KILN_BRIDGE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kiln_bridge)
install(EXPORT kiln_bridge_targets NAMESPACE kiln_bridge:: DESTINATION ${KILN_BRIDGE_CMAKE_DIR} COMPONENT bridge)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/kiln_bridgeConfig.cmake.in [=[
@PACKAGE_INIT@
# kiln_bridge::kiln_bridge: libkiln_bridge.so, the kiln coupling bridge (C and C++ APIs).
include("${CMAKE_CURRENT_LIST_DIR}/kiln_bridge_targets.cmake")
if(TARGET kiln_bridge::kiln_bridge_shared AND NOT TARGET kiln_bridge::kiln_bridge)
  add_library(kiln_bridge::kiln_bridge INTERFACE IMPORTED)
  set_target_properties(kiln_bridge::kiln_bridge PROPERTIES INTERFACE_LINK_LIBRARIES kiln_bridge::kiln_bridge_shared)
endif()
check_required_components(kiln_bridge)
]=])
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/kiln_bridgeConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/kiln_bridgeConfig.cmake
                              INSTALL_DESTINATION ${KILN_BRIDGE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kiln_bridgeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kiln_bridgeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/kiln_bridgeConfigVersion.cmake
        DESTINATION ${KILN_BRIDGE_CMAKE_DIR} COMPONENT bridge)

# pkg-config (the %...% placeholders are filled in at install time, for the prefix given there): `pkg-config --cflags --libs kiln_bridge` (shared); `--static` adds what the .a needs.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/kiln_bridge.pc.in [=[
prefix=%PREFIX%
libdir=${prefix}/%LIBDIR%
includedir=${prefix}/%INCLUDEDIR%

Name: kiln_bridge
Description: kiln's CFD-DEM coupling bridge (ZeroMQ), C and C++ APIs
Version: %VERSION%
Requires.private: libzmq
Libs: -L${libdir} -lkiln_bridge
Libs.private: -lstdc++ -lm -lpthread
Cflags: -I${includedir}
]=])
install(CODE "
  file(READ \"${CMAKE_CURRENT_BINARY_DIR}/kiln_bridge.pc.in\" pc)
  string(REPLACE \"%PREFIX%\" \"\${CMAKE_INSTALL_PREFIX}\" pc \"\${pc}\")
  string(REPLACE \"%LIBDIR%\" \"${CMAKE_INSTALL_LIBDIR}\" pc \"\${pc}\")
  string(REPLACE \"%INCLUDEDIR%\" \"${CMAKE_INSTALL_INCLUDEDIR}\" pc \"\${pc}\")
  string(REPLACE \"%VERSION%\" \"${PROJECT_VERSION}\" pc \"\${pc}\")
  file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig/kiln_bridge.pc\" \"\${pc}\")
" COMPONENT bridge)
