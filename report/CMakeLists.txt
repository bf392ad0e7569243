# Reports: result.json now; study reports and plots come with the study issue.
add_library(granudamp_report STATIC
  result_json.cpp
  trajectory_file.cpp
)
target_include_directories(granudamp_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_report PUBLIC granudamp_loader)
target_compile_definitions(granudamp_report PRIVATE GRANUDAMP_VERSION="${PROJECT_VERSION}")
target_compile_options(granudamp_report PRIVATE ${GRANUDAMP_WARNINGS})
