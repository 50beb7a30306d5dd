# DEM throughput benchmark on the LIGGGHTS peer bed (prints figures; run through liggghts_side_by_side.sh).
add_executable(dem_bed_bench dem_bed_bench.cpp)
target_link_libraries(dem_bed_bench PRIVATE kiln::particles kiln_warnings)
