# The thin executable: the command line over study, report and render.
add_executable(granudamp main.cpp verbs.cpp)
target_include_directories(granudamp SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(granudamp PRIVATE granudamp_report granudamp_render)
target_compile_definitions(granudamp PRIVATE GRANUDAMP_VERSION="${PROJECT_VERSION}"
                                             GRANUDAMP_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(granudamp PRIVATE ${GRANUDAMP_WARNINGS})
# The contract puts the executable in the build folder itself.
set_target_properties(granudamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
