find_package(GTest REQUIRED)
include(GoogleTest)

# Engine tests: unit (pieces alone) and verification (against closed-form results).
function(granudamp_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granudamp_engine GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${GRANUDAMP_WARNINGS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

granudamp_test(verify_impact verification verify_impact.cpp)
granudamp_test(verify_energy verification verify_energy.cpp)
granudamp_test(verify_friction verification verify_friction.cpp)
granudamp_test(verify_primary verification verify_primary.cpp)
granudamp_test(verify_bed verification verify_bed.cpp)

# The executable as users meet it.
add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE GRANUDAMP_EXE="$<TARGET_FILE:granudamp>"
                                            GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(cli_test PRIVATE ${GRANUDAMP_WARNINGS})
add_dependencies(cli_test granudamp)
gtest_discover_tests(cli_test PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

granudamp_test(unit_contact unit unit_contact.cpp)
granudamp_test(unit_neighbor unit unit_neighbor.cpp)

add_executable(unit_schema unit_schema.cpp)
target_link_libraries(unit_schema PRIVATE granudamp_loader GTest::gtest_main)
target_compile_definitions(unit_schema PRIVATE GRANUDAMP_DOCS="${PROJECT_SOURCE_DIR}/docs")
target_compile_options(unit_schema PRIVATE ${GRANUDAMP_WARNINGS})
gtest_discover_tests(unit_schema PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(render_test render_test.cpp)
target_link_libraries(render_test PRIVATE granudamp_render GTest::gtest_main)
target_include_directories(render_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(render_test PRIVATE GRANUDAMP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_compile_options(render_test PRIVATE ${GRANUDAMP_WARNINGS})
gtest_discover_tests(render_test PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# CI keeps fig6b's contact sheet (small) as an artefact: build/artefacts/fig6b/frames/.
add_test(NAME fig6b_contact_sheet
         COMMAND granudamp run ${PROJECT_SOURCE_DIR}/cases/fig6b.json
                 --out ${CMAKE_BINARY_DIR}/artefacts/fig6b
                 --set time.settle=0.2 --set time.duration=0.6
                 --set output.render.width=640 --set output.render.height=360)
set_tests_properties(fig6b_contact_sheet PROPERTIES LABELS render)

add_executable(unit_study unit_study.cpp)
target_link_libraries(unit_study PRIVATE granudamp_report GTest::gtest_main)
target_include_directories(unit_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(unit_study PRIVATE ${GRANUDAMP_WARNINGS})
gtest_discover_tests(unit_study PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(study_test study_test.cpp)
target_link_libraries(study_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(study_test PRIVATE GRANUDAMP_EXE="$<TARGET_FILE:granudamp>"
                                              GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(study_test PRIVATE ${GRANUDAMP_WARNINGS})
add_dependencies(study_test granudamp)
gtest_discover_tests(study_test PROPERTIES LABELS study DISCOVERY_TIMEOUT 60)
