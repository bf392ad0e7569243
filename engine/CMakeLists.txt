# The DEM engine: Eigen only; knows nothing of JSON, rendering or reports.
add_library(granudamp_engine STATIC
  contact_forces.cpp
  contact_law.cpp
  continuation_state.cpp
  diagnostics.cpp
  neighbor_list.cpp
  output_analysis.cpp
  placement.cpp
  primary_state.cpp
  run_driver.cpp
  simulation.cpp
  steady_state.cpp
  world.cpp
)
target_include_directories(granudamp_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_engine PUBLIC Eigen3::Eigen)
target_compile_options(granudamp_engine PRIVATE ${GRANUDAMP_WARNINGS})
