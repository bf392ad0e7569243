# Precompiled headers (GRANUDAMP_PCH, on by default): the third-party and standard headers
# that nearly every file of the layers above the engine parses (nlohmann/json, Eigen, the
# standard library; GoogleTest in the tests) are parsed once per build instead of once per
# file: they took 2-4 s of a file's 6-10 s (the Release build's compile time summed over
# files fell from 770 s to 646 s on 2 cores). The engine keeps none: JSON must not
# leak into it, and its files are few. scripts/sanitize.sh builds without them, so a file
# that forgets an include still fails there. ccache caches files built with a precompiled
# header only under CCACHE_SLOPPINESS=pch_defines,time_macros (or configure GRANUDAMP_PCH=OFF).
option(GRANUDAMP_PCH "Precompile the common third-party headers" ON)

set(granudamp_common_headers <algorithm> <cmath> <filesystem> <fstream> <map> <memory>
    <optional> <sstream> <string> <vector> <Eigen/Dense> <Eigen/Geometry> <nlohmann/json.hpp>)

# A precompiled header is only used with the flags it was made with: one for the libraries
# (position-independent when the Python module needs it), one for the executables (the
# compiler's default, PIE) and one for the tests (with GoogleTest). A file whose flags differ
# still compiles, from the headers themselves, only slower (-Winvalid-pch says why).
function(granudamp_pch_target name)
  add_library(${name} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch.cpp)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json ${ARGN})
  if(OpenMP_CXX_FOUND)
    target_link_libraries(${name} PRIVATE OpenMP::OpenMP_CXX)
  endif()
  target_compile_options(${name} PRIVATE ${GRANUDAMP_WARNINGS})  # -Wpedantic changes macros
endfunction()

# Gives `target` the precompiled headers of its kind: LIBRARY, EXECUTABLE or TEST.
function(granudamp_precompiled_headers target kind)
  if(NOT GRANUDAMP_PCH)
    return()
  endif()
  set(pch granudamp_pch_${kind})
  if(NOT TARGET ${pch})
    set(headers ${granudamp_common_headers})
    set(libraries "")
    if(kind STREQUAL "TEST")
      list(APPEND headers <gtest/gtest.h>)
      set(libraries GTest::gtest)
    endif()
    granudamp_pch_target(${pch} ${libraries})
    target_precompile_headers(${pch} PRIVATE ${headers})
    if(NOT kind STREQUAL "LIBRARY")
      set_target_properties(${pch} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    endif()
  endif()
  if(NOT kind STREQUAL "LIBRARY")
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  endif()
  # The headers' own folders, for a file that cannot use the precompiled form, and OpenMP's
  # flags (-fopenmp defines macros the header was made with).
  target_link_libraries(${target} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(${target} PRIVATE OpenMP::OpenMP_CXX)
  endif()
  if(kind STREQUAL "TEST")
    target_link_libraries(${target} PRIVATE GTest::gtest)
  endif()
  target_precompile_headers(${target} REUSE_FROM ${pch})
endfunction()

# Unity builds (GRANUDAMP_UNITY, on by default): the layers above the engine and the test
# programs of several files compile as one translation unit each, which parses the common
# headers once instead of once per file (the quick suite's build, docs/testing.md). Not the
# engine: its kernels' code generation is what the bits depend on. scripts/sanitize.sh builds
# without them too, so that a file that forgets an include still fails there.
option(GRANUDAMP_UNITY "Build the layers above the engine and the larger test programs as unity units" ON)
function(granudamp_unity_build)
  if(GRANUDAMP_UNITY)
    set_target_properties(${ARGN} PROPERTIES UNITY_BUILD ON)
  endif()
endfunction()
