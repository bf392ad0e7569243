# The DEM engine: Eigen and FFTW only; knows nothing of JSON, rendering or reports.
add_library(granudamp_engine STATIC
  contact_forces.cpp
  contact_lanes.cpp
  contact_lanes_portable.cpp
  contact_law.cpp
  continuation_state.cpp
  diagnostics.cpp
  drive_frame.cpp
  drive_signal.cpp
  neighbor_list.cpp
  placement.cpp
  primary_state.cpp
  random_signal.cpp
  real_fft.cpp
  run_driver.cpp
  simulation.cpp
  steady_state.cpp
  structure_response.cpp
  world.cpp
  world_sort.cpp
  world_state.cpp
  # The statistics module: the interval type, the distributions, the estimators of a series
  # and every combination of intervals, the spectra, the free decay's peaks, in a folder of
  # its own.
  statistics/bed_force.cpp
  statistics/decay_analysis.cpp
  statistics/distributions.cpp
  statistics/interval.cpp
  statistics/output_analysis.cpp
  statistics/spectral.cpp
)
target_include_directories(granudamp_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/statistics)
target_link_libraries(granudamp_engine PUBLIC Eigen3::Eigen PRIVATE PkgConfig::FFTW3)
# Threads over one large bed (World's team); without OpenMP a world runs on one thread.
if(OpenMP_CXX_FOUND)
  target_link_libraries(granudamp_engine PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_options(granudamp_engine PRIVATE ${GRANUDAMP_WARNINGS})

# The contact law's lanes: vectorized (OpenMP's simd pragma, no threads), and compiled without
# fused multiply-adds so that every instruction set gives the same bits; square roots without
# errno (the same roots, as instructions the vectorizer can use).
set(GRANUDAMP_LANE_FLAGS -fopenmp-simd -ffp-contract=off -fno-math-errno)
set_source_files_properties(contact_lanes_portable.cpp PROPERTIES COMPILE_OPTIONS "${GRANUDAMP_LANE_FLAGS}")
if(GRANUDAMP_AVX512)
  target_sources(granudamp_engine PRIVATE contact_lanes_avx512.cpp)
  # (GCC 12's AVX-512 headers set off -Wmaybe-uninitialized inside their own intrinsics,
  # GCC bug 105593: not ours to mend.)
  set_source_files_properties(contact_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "${GRANUDAMP_LANE_FLAGS};-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mprefer-vector-width=512;-Wno-maybe-uninitialized")
  target_compile_definitions(granudamp_engine PRIVATE GRANUDAMP_HAVE_AVX512)
endif()
