# Benchmarks: each subfolder with a CMakeLists.txt builds its programs (they print figures; no
# benchmark is a test).
file(GLOB bench_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS bench_dirs)
  get_filename_component(name ${dir} NAME)
  if((name STREQUAL "bridge" AND NOT KILN_WITH_BRIDGE) OR (name STREQUAL "fluid" AND NOT KILN_WITH_FLUID))
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
