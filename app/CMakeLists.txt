# The verbs of the command line (a library: the executable and the Python module share them)
# and the thin executable over them.
add_library(granudamp_verbs STATIC verbs.cpp)
target_include_directories(granudamp_verbs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_verbs PUBLIC granudamp_report granudamp_render)
target_compile_definitions(granudamp_verbs PRIVATE GRANUDAMP_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(granudamp_verbs PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp_verbs LIBRARY)

add_executable(granudamp main.cpp)
target_include_directories(granudamp SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(granudamp PRIVATE granudamp_verbs)
target_compile_definitions(granudamp PRIVATE GRANUDAMP_VERSION="${PROJECT_VERSION}")
target_compile_options(granudamp PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp EXECUTABLE)
# The contract puts the executable in the build folder itself.
set_target_properties(granudamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
