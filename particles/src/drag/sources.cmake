# Gas-particle drag laws (beta_i of F = beta_i (u_g - u_p)) and their registry.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/drag_law.cpp
  ${CMAKE_CURRENT_LIST_DIR}/schiller_naumann.cpp
  ${CMAKE_CURRENT_LIST_DIR}/di_felice.cpp
  ${CMAKE_CURRENT_LIST_DIR}/richardson_zaki.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wen_yu.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gidaspow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/huilin_gidaspow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ganser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/morsi_alexander.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
