# Writes code_version.hpp with the commit (and a digest of uncommitted changes), so that a
# study's cached points are reused only by the code that produced them. Runs at every build;
# the header is rewritten only when the version changed.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE no_git)
if(no_git)
  set(GRANUDAMP_CODE_VERSION "${VERSION}")
else()
  execute_process(COMMAND git diff HEAD -- engine loader report
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes ERROR_QUIET)
  set(GRANUDAMP_CODE_VERSION "${VERSION}+${commit}")
  if(changes)
    string(SHA1 digest "${changes}")
    string(SUBSTRING "${digest}" 0 8 digest)
    string(APPEND GRANUDAMP_CODE_VERSION "-modified-${digest}")
  endif()
endif()
set(content "#pragma once\n#define GRANUDAMP_CODE_VERSION \"${GRANUDAMP_CODE_VERSION}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous)
endif()
if(NOT content STREQUAL previous)
  file(WRITE ${OUTPUT} "${content}")
endif()
