# Reports: result.json of a run, trajectories, and parameter studies (plan, runner, report).
add_library(granudamp_report STATIC
  bench.cpp
  claims.cpp
  peak_search.cpp
  plot.cpp
  progress.cpp
  reproduction_page.cpp
  result_json.cpp
  study_plan.cpp
  study_plots.cpp
  study_report.cpp
  study_ranks.cpp
  study_runner.cpp
  study_start.cpp
  trajectory_file.cpp
)
# The code version keys the study cache: regenerated at every build.
set(code_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/code_version.hpp)
add_custom_target(granudamp_code_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${code_version_header} -P ${PROJECT_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${code_version_header}
  COMMENT "Code version for the study cache")
add_dependencies(granudamp_report granudamp_code_version)
target_include_directories(granudamp_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                            PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(granudamp_report PUBLIC granudamp_loader Threads::Threads)
target_compile_definitions(granudamp_report PRIVATE GRANUDAMP_VERSION="${PROJECT_VERSION}")
target_compile_options(granudamp_report PRIVATE ${GRANUDAMP_WARNINGS})
if(MPI_CXX_FOUND)
  target_link_libraries(granudamp_report PRIVATE MPI::MPI_CXX)
  target_compile_definitions(granudamp_report PUBLIC GRANUDAMP_HAVE_MPI=1)
else()
  target_compile_definitions(granudamp_report PUBLIC GRANUDAMP_HAVE_MPI=0)
endif()
