# The harness (csbench), Google Benchmark micro-benchmarks and peer comparisons.
# cs_harness: everything of csbench but main(), so tests can drive sweeps and
# comparisons directly.
add_library(cs_harness STATIC
  csbench/cmd_check.cpp
  csbench/cmd_compare.cpp
  csbench/cmd_hugoniot.cpp
  csbench/cmd_materials.cpp
  csbench/cmd_measure.cpp
  csbench/cmd_run.cpp
  csbench/cmd_sweep.cpp
  csbench/compare.cpp
  csbench/mpi_context.cpp
  csbench/output_dir.cpp
  csbench/output_lock.cpp
  csbench/solver_dispatch.cpp
  csbench/sweep.cpp
)
target_include_directories(cs_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/csbench)
target_link_libraries(cs_harness PUBLIC cs_common CLI11::CLI11 MPI::MPI_CXX PRIVATE cs_warnings)
target_compile_definitions(cs_harness PRIVATE CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(solver sph fem)
  if(TARGET cs_${solver})
    string(TOUPPER ${solver} SOLVER)
    target_link_libraries(cs_harness PUBLIC cs_${solver})
    target_compile_definitions(cs_harness PRIVATE CS_HAVE_${SOLVER}=1)
  endif()
endforeach()

add_executable(csbench csbench/main.cpp)
target_link_libraries(csbench PRIVATE cs_harness cs_warnings)

add_executable(bench_material_update micro/bench_material_update.cpp)
target_link_libraries(bench_material_update PRIVATE cs_common benchmark::benchmark cs_warnings)

# What a thread pays to read what another core wrote (sph/include/cs/sph/parallel.hpp).
find_package(Threads REQUIRED)
add_executable(bench_core_to_core_latency micro/core_to_core_latency.cpp)
target_link_libraries(bench_core_to_core_latency PRIVATE Threads::Threads cs_warnings)

# Each solver keeps its own benchmarks in benchmarks/micro/<solver>.cmake.
foreach(solver sph fem)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro/${solver}.cmake AND TARGET cs_${solver})
    include(${CMAKE_CURRENT_SOURCE_DIR}/micro/${solver}.cmake)
  endif()
endforeach()
