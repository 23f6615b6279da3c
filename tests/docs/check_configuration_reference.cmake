# Fails when docs/configuration.md differs from what `saferpath config reference` generates.
execute_process(COMMAND ${CLI} config reference OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "saferpath config reference failed (exit ${rc})")
endif()
file(READ ${DOC} committed)
if(NOT generated STREQUAL committed)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/configuration.generated.md "${generated}")
  message(FATAL_ERROR "docs/configuration.md is stale: regenerate it with scripts/update-docs "
                      "(generated version written to ${CMAKE_CURRENT_BINARY_DIR}/configuration.generated.md)")
endif()
