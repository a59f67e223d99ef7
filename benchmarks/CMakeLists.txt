# The harness (csbench), Google Benchmark micro-benchmarks and peer comparisons.
add_executable(csbench
  csbench/main.cpp
  csbench/cmd_check.cpp
  csbench/cmd_hugoniot.cpp
  csbench/cmd_materials.cpp
  csbench/cmd_run.cpp
  csbench/cmd_sweep.cpp
  csbench/mpi_context.cpp
  csbench/solver_dispatch.cpp
  csbench/sweep.cpp
)
target_link_libraries(csbench PRIVATE cs_common CLI11::CLI11 MPI::MPI_CXX cs_warnings)
foreach(solver sph fem)
  if(TARGET cs_${solver})
    string(TOUPPER ${solver} SOLVER)
    target_link_libraries(csbench PRIVATE cs_${solver})
    target_compile_definitions(csbench PRIVATE CS_HAVE_${SOLVER}=1)
  endif()
endforeach()

add_executable(bench_material_update micro/bench_material_update.cpp)
target_link_libraries(bench_material_update PRIVATE cs_common benchmark::benchmark cs_warnings)

# Each solver keeps its own benchmarks in benchmarks/micro/<solver>.cmake.
foreach(solver sph fem)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro/${solver}.cmake AND TARGET cs_${solver})
    include(${CMAKE_CURRENT_SOURCE_DIR}/micro/${solver}.cmake)
  endif()
endforeach()
