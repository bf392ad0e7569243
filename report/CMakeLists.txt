# What a person reads: result.json of a run, a study's report.json, points.csv and plots
# (gnuplot), the reproduction page and the paper's findings, the fidelity ladders' tables.
add_library(granudamp_report STATIC
  bench_report.cpp
  claim_judging.cpp
  claims.cpp
  curve_series.cpp
  design_page.cpp
  design_report.cpp
  drive_report.cpp
  findings/acrylic_peaks_lowest.cpp
  findings/damping_lowers_peak.cpp
  findings/floor_contacts_grow_with_length.cpp
  findings/height_and_width_matter_little.cpp
  findings/optimum_rises_with_mass_ratio.cpp
  findings/radius_moves_optimum.cpp
  findings/response_falls_with_mass_ratio.cpp
  plot.cpp
  reproduction_page.cpp
  result_json.cpp
  run_warnings.cpp
  study_plots.cpp
  study_report.cpp
)
target_include_directories(granudamp_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_report PUBLIC granudamp_study)
target_compile_definitions(granudamp_report PRIVATE GRANUDAMP_VERSION="${PROJECT_VERSION}")
target_compile_options(granudamp_report PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp_report LIBRARY)
granudamp_unity_build(granudamp_report)
