# docs/models.md must be exactly what `kiln-particles --list-models` and then `kiln-fluid
# --list-models` print (regenerate with
# { ./build/particles/kiln-particles --list-models; ./build/fluid/kiln-fluid --list-models; } > docs/models.md).
set(generated "")
foreach(exe ${EXE} ${FLUID_EXE})
  execute_process(COMMAND ${exe} --list-models OUTPUT_VARIABLE part RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${exe} --list-models failed")
  endif()
  string(APPEND generated "${part}")
endforeach()
file(READ ${DOC} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "docs/models.md is out of date: regenerate it with "
                      "{ kiln-particles --list-models; kiln-fluid --list-models; } > docs/models.md")
endif()
