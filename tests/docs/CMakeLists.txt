# Documentation that must stay true: scene keys documented, the model list generated from the registries.
add_test(NAME docs.scene_keys_documented
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_keys.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.models_md_matches_registries
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:kiln-particles> -DFLUID_EXE=$<TARGET_FILE:kiln-fluid> -DDOC=${PROJECT_SOURCE_DIR}/docs/models.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_models_md.cmake)
set_tests_properties(docs.scene_keys_documented docs.models_md_matches_registries PROPERTIES LABELS unit)
