# Studies: the study file's plan, its points and jobs, the point store (the cache of finished
# points), the steady-state runs of each point on a pool of threads or over MPI ranks, the peak
# search, progress, and the fidelity ladders' runs. Writes nothing a person reads: report/ does.
set(study_ranks_source study_ranks_single.cpp)
if(MPI_CXX_FOUND)
  set(study_ranks_source study_ranks_mpi.cpp study_ranks_messages.cpp)
endif()
add_library(granudamp_study STATIC
  bench_ladders.cpp
  bench_rungs.cpp
  bench_samples.cpp
  design_plan.cpp
  design_search.cpp
  launch_environment.cpp
  peak_search.cpp
  point_keys.cpp
  point_outcome.cpp
  point_store.cpp
  prediction.cpp
  checkpoint_file.cpp
  progress.cpp
  stop_signals.cpp
  study_session.cpp
  record_cache.cpp
  study_jobs.cpp
  study_outcome.cpp
  study_plan.cpp
  study_runner.cpp
  ${study_ranks_source}
)
# The code version keys the point cache: regenerated at every build.
set(code_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/code_version.hpp)
add_custom_target(granudamp_code_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${code_version_header} -P ${PROJECT_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${code_version_header}
  COMMENT "Code version for the study cache")
add_dependencies(granudamp_study granudamp_code_version)
target_include_directories(granudamp_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(granudamp_study PUBLIC granudamp_loader Threads::Threads)
target_compile_options(granudamp_study PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp_study LIBRARY)
granudamp_unity_build(granudamp_study)
if(MPI_CXX_FOUND)
  target_link_libraries(granudamp_study PRIVATE MPI::MPI_CXX)
endif()
