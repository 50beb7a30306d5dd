# Contact force models ([contact] model = ...): one file pair per model, one row in registry.cpp.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/linear_spring_dashpot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hertz_mindlin.cpp
  ${CMAKE_CURRENT_LIST_DIR}/walton_hysteresis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
# The pair loops call sqrt on non-negative arguments only: without errno handling GCC emits a bare
# sqrtsd (no branch to libm per contact). KILN_DEM_NATIVE=ON also tunes them for this CPU (FMA,
# AVX2: about 5% faster on the peer bed; the binary then runs only on CPUs of that kind).
option(KILN_DEM_NATIVE "Compile the DEM contact kernels with -march=native" OFF)
set(kiln_dem_kernel_flags -fno-math-errno)
if(KILN_DEM_NATIVE)
  list(APPEND kiln_dem_kernel_flags -march=native)
endif()
set_source_files_properties(
  ${CMAKE_CURRENT_LIST_DIR}/linear_spring_dashpot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hertz_mindlin.cpp
  ${CMAKE_CURRENT_LIST_DIR}/walton_hysteresis.cpp
  PROPERTIES COMPILE_OPTIONS "${kiln_dem_kernel_flags}")
