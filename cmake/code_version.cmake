# Writes code_version.hpp: the project version and a digest of the sources that compute a
# study point (the engine, the case loader, the study plan, runner and jobs, the points'
# keys, store and outcome), so that cached points are reused only by code that would
# compute them the same way, while changes to plots, pages or documentation keep the cache. Runs at every build; the header is rewritten only when
# the version changed.
file(GLOB sources ${SOURCE_DIR}/engine/*.?pp ${SOURCE_DIR}/engine/statistics/*.?pp ${SOURCE_DIR}/loader/*.?pp
     ${SOURCE_DIR}/study/study_plan*.?pp ${SOURCE_DIR}/study/study_runner.?pp
     ${SOURCE_DIR}/study/study_jobs.?pp ${SOURCE_DIR}/study/point_*.?pp)
list(SORT sources)
set(all "")
foreach(source IN LISTS sources)
  file(READ ${source} text)
  string(APPEND all "${text}")
endforeach()
string(SHA1 digest "${all}")
string(SUBSTRING "${digest}" 0 12 digest)
set(content "#pragma once\n#define GRANUDAMP_CODE_VERSION \"${VERSION}+${digest}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous)
endif()
if(NOT content STREQUAL previous)
  file(WRITE ${OUTPUT} "${content}")
endif()
