# Run at build time (cmake -P): writes OUT, a header defining SAFERPATH_GIT_REVISION as the
# short revision of SOURCE_DIR's checkout ("-dirty" when tracked files have uncommitted
# changes; "unknown" without git or a checkout). OUT is rewritten only when the text changes,
# so a build without a new commit recompiles nothing.
set(revision "unknown")
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND head)
    set(revision ${head})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0 AND changes)
      set(revision "${revision}-dirty")
    endif()
  endif()
endif()
set(text "// Generated at build time by cmake/WriteGitRevision.cmake.\n#pragma once\n#define SAFERPATH_GIT_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
