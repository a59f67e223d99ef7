# ColdSprayBench — cold-spray particle impacts by SPH and by a deal.II FEM reference.
cmake_minimum_required(VERSION 3.22)

# deal.II (fem_reference/) fixes the language level: its targets force -std=c++17
# (DESIGN.md, pitfalls), so the whole project is C++17.
project(ColdSprayBench VERSION 0.29.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

option(CS_WITH_SPH "Build the SPH solver (sph/)" ON)
option(CS_WITH_FEM "Build the deal.II FEM reference solver (fem_reference/)" ON)
option(CS_WERROR "Treat compiler warnings as errors" OFF)
option(CS_NATIVE_ARCH "Compile the SPH pair loops for this machine's CPU (-march=native)" ON)

# --- Dependencies: Debian 12 packages only (scripts/install_deps.sh) ---------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(MPI REQUIRED COMPONENTS C CXX)
# deal.II 9.4 links the OpenMPI build of HDF5; the serial one must never enter
# the same binary (DESIGN.md, pitfalls).
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Found a serial HDF5 (${HDF5_C_LIBRARIES}); install libhdf5-openmpi-dev")
endif()
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# One interface target carries the project's warning set.
add_library(cs_warnings INTERFACE)
target_compile_options(cs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${CS_WERROR}>:-Werror>)

enable_testing()

add_subdirectory(common)
# Each solver directory joins the build once it has its CMakeLists.txt.
if(CS_WITH_SPH AND EXISTS ${PROJECT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()
if(CS_WITH_FEM AND EXISTS ${PROJECT_SOURCE_DIR}/fem_reference/CMakeLists.txt)
  add_subdirectory(fem_reference)
endif()
add_subdirectory(benchmarks)
add_subdirectory(tests)
