# docs/models.md must be exactly what `kiln-particles --list-models` prints (regenerate with
# ./build/particles/kiln-particles --list-models > docs/models.md).
execute_process(COMMAND ${EXE} --list-models OUTPUT_VARIABLE generated RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "kiln-particles --list-models failed")
endif()
file(READ ${DOC} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "docs/models.md is out of date: regenerate it with kiln-particles --list-models > docs/models.md")
endif()
