# Case, study and design files into plain structs (the only place strings stop), and the file
# formats: trajectories, files written atomically.
add_library(granudamp_loader STATIC
  case_document.cpp
  case_loader.cpp
  excitation_loader.cpp
  case_schema.cpp
  child_process.cpp
  design_loader.cpp
  design_schema.cpp
  file_io.cpp
  material_library.cpp
  schema.cpp
  study_curves.cpp
  study_loader.cpp
  study_schema.cpp
  timeseries_file.cpp
  trajectory_file.cpp
  validator.cpp
)
target_include_directories(granudamp_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_loader PUBLIC granudamp_engine nlohmann_json::nlohmann_json)
target_compile_options(granudamp_loader PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp_loader LIBRARY)
granudamp_unity_build(granudamp_loader)
