# The application services: a run, a study, a design, a reproduction and a bench, each into a
# directory, their results typed. The executable's verbs and the Python module both call them.
add_library(granudamp_service STATIC
  bench_service.cpp
  design_service.cpp
  output_directory.cpp
  prediction_service.cpp
  reproduction_service.cpp
  run_service.cpp
  study_service.cpp
  study_start.cpp
)
target_include_directories(granudamp_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_service PUBLIC granudamp_report granudamp_render)
target_compile_definitions(granudamp_service PRIVATE GRANUDAMP_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(granudamp_service PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp_service LIBRARY)
granudamp_unity_build(granudamp_service)
