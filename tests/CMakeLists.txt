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
