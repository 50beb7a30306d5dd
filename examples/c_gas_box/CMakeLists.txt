# Builds the gas box against an installed kiln bridge, as an outside project would:
#   cmake -S examples/c_gas_box -B gb -DCMAKE_PREFIX_PATH=<prefix> && cmake --build gb
cmake_minimum_required(VERSION 3.16)
project(kiln_gas_box C)
find_package(kiln_bridge 0.1 REQUIRED)

add_executable(gas_box main.c gas_box.c)
target_link_libraries(gas_box PRIVATE kiln_bridge::kiln_bridge)

add_library(gas_box_plugin MODULE gas_box.c)
target_link_libraries(gas_box_plugin PRIVATE kiln_bridge::kiln_bridge)

add_executable(gas_box_host plugin_host.c)
target_link_libraries(gas_box_host PRIVATE ${CMAKE_DL_LIBS})
