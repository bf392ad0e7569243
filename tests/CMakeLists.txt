find_package(GTest REQUIRED)
include(GoogleTest)

# Each test of a GoogleTest program becomes a ctest test.
# COST n: ctest starts costlier tests first, so that a slow one does not end a run alone (it
# has no timings yet on a fresh machine).
# TWO_CORES filter: the tests that the gtest filter names run on two threads (a team, or
# --jobs 2); ctest gives them two of its -j slots. Beside another test they crawl, OpenMP's
# waits spinning: a 3-thread test took 42 s so, 14 s alone. (The MPI tests are better shared:
# their ranks wait more than they compute.)
function(granudamp_discover_tests name label cost twoCores)
  set(properties LABELS ${label} COST ${cost})
  if(twoCores)
    gtest_discover_tests(${name} TEST_FILTER "${twoCores}"
                         PROPERTIES ${properties} PROCESSORS 2 DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "-${twoCores}"
                         PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES ${properties} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# A test program over one library: unit (pieces alone) and verification (against
# closed-form results).
function(granudamp_library_test name label library)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "COST;TWO_CORES" "")
  if(NOT arg_COST)
    set(arg_COST 0)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_options(${name} PRIVATE ${GRANUDAMP_WARNINGS})
  granudamp_precompiled_headers(${name} TEST)
  granudamp_discover_tests(${name} ${label} ${arg_COST} "${arg_TWO_CORES}")
endfunction()
function(granudamp_test name label)
  granudamp_library_test(${name} ${label} granudamp_engine ${ARGN})
endfunction()

# The executable as users meet it.
function(granudamp_cli_test name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "COST;TWO_CORES" "")
  if(NOT arg_COST)
    set(arg_COST 0)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE GRANUDAMP_EXE="$<TARGET_FILE:granudamp>"
                                             GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")
  target_compile_options(${name} PRIVATE ${GRANUDAMP_WARNINGS})
  add_dependencies(${name} granudamp)
  granudamp_precompiled_headers(${name} TEST)
  granudamp_discover_tests(${name} ${label} ${arg_COST} "${arg_TWO_CORES}")
endfunction()

granudamp_test(verify_impact verification verify_impact.cpp)
granudamp_test(verify_energy verification verify_energy.cpp)
granudamp_test(verify_friction verification verify_friction.cpp)
granudamp_test(verify_primary verification verify_primary.cpp COST 50)
# The drives beyond the paper's shaker (one program: each test program costs a precompiled
# header and a link in the quick suite's build).
granudamp_test(verify_drives verification verify_drives.cpp verify_drive_energy.cpp
               verify_vertical.cpp verify_characterization.cpp verify_modes.cpp COST 50)
granudamp_test(verify_bed verification verify_bed.cpp COST 200
               TWO_CORES Determinism.AnyThreadCountGivesTheOneThreadBits)

granudamp_cli_test(cli_test cli run_verb_test.cpp validate_verb_test.cpp render_verb_test.cpp
                   full_disk_test.cpp drive_inputs_test.cpp predict_verb_test.cpp COST 10)
granudamp_cli_test(study_test study study_test.cpp COST 20)
granudamp_cli_test(bench_test study bench_test.cpp COST 60 TWO_CORES BenchVerb.QuickBench*)
granudamp_cli_test(design_test study design_test.cpp COST 10)
granudamp_cli_test(timeseries_test cli timeseries_test.cpp)
granudamp_cli_test(checkpoint_test cli checkpoint_test.cpp COST 15)
target_link_libraries(timeseries_test PRIVATE granudamp_engine)
if(MPI_CXX_FOUND)
  # Three ranks on any machine: OpenMPI wants leave to put more ranks than cores (and to run
  # as root, as CI does); MPICH needs neither.
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpiexec_version
                  ERROR_QUIET)
  set(mpiexec_flags "")
  if(mpiexec_version MATCHES "Open MPI|OpenRTE")
    set(mpiexec_flags "--oversubscribe --allow-run-as-root")
  endif()
  granudamp_cli_test(mpi_test mpi mpi_test.cpp COST 10)
  target_compile_definitions(mpi_test PRIVATE GRANUDAMP_MPIEXEC="${MPIEXEC_EXECUTABLE}"
                                              GRANUDAMP_MPIEXEC_FLAGS="${mpiexec_flags}")
endif()

granudamp_test(unit_contact unit unit_contact.cpp)
granudamp_test(unit_lanes unit unit_lanes.cpp)
if(GRANUDAMP_AVX512)
  target_compile_definitions(unit_lanes PRIVATE GRANUDAMP_HAVE_AVX512)
endif()
granudamp_test(unit_neighbor unit unit_neighbor.cpp)
granudamp_test(unit_allocation unit unit_allocation.cpp)
granudamp_test(unit_checkpoint unit unit_checkpoint.cpp COST 30)
granudamp_test(unit_drives unit unit_decay.cpp unit_drive_frame.cpp unit_spectral.cpp
               unit_random_signal.cpp unit_structure_response.cpp)
# One translation unit each (their files share no file-local names): 10 s of CPU less.
granudamp_unity_build(unit_drives verify_drives)

granudamp_library_test(stability_test stability granudamp_loader
                       stability_bed_test.cpp stability_contacts_test.cpp stability_energy_test.cpp
                       stability_nonfinite_test.cpp stability_primary_test.cpp COST 25)
target_compile_definitions(stability_test PRIVATE GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")

# The loaders' fuzz target: its corpus is replayed in every build (CI); a clang build with
# GRANUDAMP_FUZZ=ON fuzzes it with libFuzzer (docs/testing.md).
add_executable(fuzz_replay fuzz/fuzz_loader.cpp fuzz/fuzz_replay.cpp)
target_link_libraries(fuzz_replay PRIVATE granudamp_study)
target_compile_definitions(fuzz_replay PRIVATE GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")
target_compile_options(fuzz_replay PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(fuzz_replay EXECUTABLE)
add_test(NAME fuzz_corpus_replay COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(fuzz_corpus_replay PROPERTIES LABELS unit)
# The layers include one way (docs/architecture.md): fails naming each include that goes up.
add_test(NAME layers COMMAND ${PROJECT_SOURCE_DIR}/scripts/layers.sh)
set_tests_properties(layers PROPERTIES LABELS unit)
if(GRANUDAMP_FUZZ)
  add_executable(fuzz_loader fuzz/fuzz_loader.cpp)
  target_link_libraries(fuzz_loader PRIVATE granudamp_study)
  target_compile_definitions(fuzz_loader PRIVATE GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")
  target_compile_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
endif()

granudamp_library_test(unit_schema unit granudamp_loader unit_schema.cpp)
target_compile_definitions(unit_schema PRIVATE GRANUDAMP_DOCS="${PROJECT_SOURCE_DIR}/docs")
granudamp_library_test(unit_study unit granudamp_study
                       steady_state_test.cpp steady_state_run_test.cpp continuation_state_test.cpp
                       interval_test.cpp point_outcome_test.cpp peak_search_test.cpp
                       bench_ladders_test.cpp study_loader_test.cpp prediction_test.cpp COST 100)
granudamp_library_test(unit_design unit granudamp_study unit_design.cpp)
granudamp_library_test(unit_output_analysis unit granudamp_engine unit_output_analysis.cpp)

granudamp_library_test(report_test unit granudamp_report
                       claims_test.cpp design_report_test.cpp plot_test.cpp
                       reproduction_page_test.cpp run_warnings_test.cpp study_plots_test.cpp)
target_link_libraries(report_test PRIVATE granudamp_render)  # reads the plots back as PNG
target_compile_definitions(report_test PRIVATE GRANUDAMP_CASES="${PROJECT_SOURCE_DIR}/cases")
granudamp_library_test(render_test render granudamp_render render_test.cpp
                       render_vertical_test.cpp)
target_compile_definitions(render_test PRIVATE GRANUDAMP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden")

# CI keeps fig6b's contact sheet (small) as an artefact: build/artefacts/fig6b/frames/.
add_test(NAME fig6b_contact_sheet
         COMMAND granudamp run ${PROJECT_SOURCE_DIR}/cases/fig6b.json
                 --out ${CMAKE_BINARY_DIR}/artefacts/fig6b
                 --set time.settle=0.2 --set time.duration=0.6
                 --set output.render.width=640 --set output.render.height=360)
set_tests_properties(fig6b_contact_sheet PROPERTIES LABELS render)

# The paper's Figure 5(a) reproduced end to end at preview fidelity; CI keeps the folder
# (index.html, the study's PNGs, report.json) as an artefact: build/artefacts/reproduce/.
add_test(NAME reproduce_fig5a
         COMMAND granudamp reproduce fig5a --out ${CMAKE_BINARY_DIR}/artefacts/reproduce)
set_tests_properties(reproduce_fig5a PROPERTIES LABELS reproduce FIXTURES_SETUP reproduction COST 300
                                               TIMEOUT 900)
# One ctest entry (not discovered per case) so that it can wait for the reproduction.
add_executable(browser_test browser_test.cpp)
target_link_libraries(browser_test PRIVATE granudamp_render GTest::gtest_main
                                           nlohmann_json::nlohmann_json)
target_include_directories(browser_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(browser_test PRIVATE
                           GRANUDAMP_EXE="$<TARGET_FILE:granudamp>"
                           GRANUDAMP_REPRODUCTION="${CMAKE_BINARY_DIR}/artefacts/reproduce"
                           GRANUDAMP_REPRODUCTION_FIG6="${CMAKE_BINARY_DIR}/artefacts/reproduce_fig6b")
target_compile_options(browser_test PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(browser_test TEST)
add_test(NAME browser_test COMMAND browser_test --gtest_filter=-*Figure6*)
set_tests_properties(browser_test PROPERTIES LABELS reproduce FIXTURES_REQUIRED reproduction)
# Figure 6(b) short and small, its page with the video, played in the browser, and a
# screenshot of its contact sheet, frames and video frames checked (seconds).
add_test(NAME reproduce_fig6b_short
         COMMAND granudamp reproduce fig6b --out ${CMAKE_BINARY_DIR}/artefacts/reproduce_fig6b
                 --set time.settle=0.2 --set time.duration=0.6
                 --set output.render.width=640 --set output.render.height=360)
set_tests_properties(reproduce_fig6b_short PROPERTIES LABELS render FIXTURES_SETUP fig6_reproduction)
add_test(NAME browser_video_test COMMAND browser_test --gtest_filter=*Figure6*)
set_tests_properties(browser_video_test PROPERTIES LABELS render FIXTURES_REQUIRED fig6_reproduction)

# The Python module (python/) with pytest, and the example that plots a study with matplotlib
# (headless: the Agg backend), where the module is built.
if(pybind11_FOUND)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example_frequency_response
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/frequency_response.py
                   --quick --out ${CMAKE_CURRENT_BINARY_DIR}/python_example)
  add_test(NAME python_example_spectrum
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/spectrum.py
                   --quick --out ${CMAKE_CURRENT_BINARY_DIR}/python_example_spectrum)
  set_tests_properties(python_module python_example_frequency_response python_example_spectrum
                       PROPERTIES
                       LABELS python
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MPLBACKEND=Agg")
endif()

# More programs as one translation unit each (their files share no file-local names): each
# source of a test program costs a compile of GoogleTest's and the fixtures' headers, which the
# quick suite's build pays in full (docs/testing.md).
granudamp_unity_build(unit_study cli_test stability_test report_test)
