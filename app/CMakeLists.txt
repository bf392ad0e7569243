# The executable: main.cpp and a file per verb (its options and printing) over the
# application services (app/service/), which the Python module calls too.
add_subdirectory(service)

add_executable(granudamp
  main.cpp
  bench_verb.cpp
  predict_verb.cpp
  design_verb.cpp
  render_verb.cpp
  reproduce_verb.cpp
  run_verb.cpp
  study_verb.cpp
  validate_verb.cpp
  verb_options.cpp
)
target_include_directories(granudamp SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(granudamp PRIVATE granudamp_service)
target_compile_definitions(granudamp PRIVATE GRANUDAMP_VERSION="${PROJECT_VERSION}")
target_compile_options(granudamp PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp EXECUTABLE)
# The contract puts the executable in the build folder itself.
set_target_properties(granudamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
