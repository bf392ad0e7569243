cmake_minimum_required(VERSION 3.22)
project(granudamp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANUDAMP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GRANUDAMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# clang only: the libFuzzer target tests/fuzz (build with -fsanitize=fuzzer-no-link, see
# docs/testing.md).
option(GRANUDAMP_FUZZ "Build the libFuzzer target of the case and study loaders" OFF)
# Studies over MPI ranks (mpirun, srun). AUTO: when an MPI library is installed.
# A second contact kernel for AVX-512, chosen at run time (x86-64 with a compiler that has it);
# the portable kernel stays in every build, so the binary runs on any x86-64.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx512f -mavx512dq -mavx512vl -mavx512bw" GRANUDAMP_COMPILER_HAS_AVX512)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND GRANUDAMP_COMPILER_HAS_AVX512)
  set(avx512_default ON)
else()
  set(avx512_default OFF)
endif()
option(GRANUDAMP_AVX512 "Build the AVX-512 contact kernel (dispatched at run time)" ${avx512_default})
set(GRANUDAMP_MPI AUTO CACHE STRING "Build with MPI: AUTO, ON or OFF")
set_property(CACHE GRANUDAMP_MPI PROPERTY STRINGS AUTO ON OFF)

# Our code builds without warnings; third-party headers are included as SYSTEM.
set(GRANUDAMP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_package(Threads REQUIRED)
# FFTW: the random drives' synthesis and the spectra of their responses (docs/excitations.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(OpenMP COMPONENTS CXX)
# The C API from C++: the C++ bindings were removed in MPI 3.
set(MPI_CXX_SKIP_MPICXX ON)
if(GRANUDAMP_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(GRANUDAMP_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "granudamp: studies over MPI ranks (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "granudamp: no MPI; studies run on threads (GRANUDAMP_MPI=${GRANUDAMP_MPI})")
endif()

# The Python module (python/): AUTO builds it when pybind11 and Python's headers are there.
# Its static libraries must then be position-independent; -fno-semantic-interposition keeps
# the code the compiler makes for them as fast as without (no call is interposable).
set(GRANUDAMP_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
set_property(CACHE GRANUDAMP_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(NOT GRANUDAMP_PYTHON STREQUAL "OFF")
  # Debian's interpreter, the one its numpy and pytest packages are for (not another on PATH).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  if(GRANUDAMP_PYTHON STREQUAL "ON")
    find_package(pybind11 CONFIG REQUIRED)
  else()
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(pybind11_FOUND)
  message(STATUS "granudamp: the Python module (Python ${Python_VERSION}, pybind11 ${pybind11_VERSION})")
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
else()
  message(STATUS "granudamp: no Python module (GRANUDAMP_PYTHON=${GRANUDAMP_PYTHON}; needs pybind11-dev, python3-dev)")
endif()

include(cmake/precompiled_headers.cmake)

# Data flow, one way: engine <- loader <- study <- report <- app, and loader <- render <- app.
add_subdirectory(engine)
add_subdirectory(loader)
add_subdirectory(study)
add_subdirectory(report)
add_subdirectory(render)
add_subdirectory(app)
if(pybind11_FOUND)
  add_subdirectory(python)
endif()

if(GRANUDAMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANUDAMP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
