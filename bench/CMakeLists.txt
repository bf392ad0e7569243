find_package(benchmark REQUIRED)

add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE granudamp_engine benchmark::benchmark)
target_include_directories(bench_step PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # scene builders
target_compile_options(bench_step PRIVATE ${GRANUDAMP_WARNINGS})

add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE granudamp_engine benchmark::benchmark)
target_include_directories(bench_contact PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # scene builders
target_compile_options(bench_contact PRIVATE ${GRANUDAMP_WARNINGS})

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE granudamp_render benchmark::benchmark)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # frame builders
target_compile_options(bench_render PRIVATE ${GRANUDAMP_WARNINGS})
