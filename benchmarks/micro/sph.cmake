# SPH micro-benchmarks (issue 3): one solver step on the seed case.
add_executable(bench_sph_step micro/bench_sph_step.cpp)
target_link_libraries(bench_sph_step PRIVATE cs_sph benchmark::benchmark cs_warnings)
target_compile_definitions(bench_sph_step PRIVATE CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Peer comparison with PySPH's Taylor bar (benchmarks/peer/pysph_taylor_bar/).
add_executable(sph_peer_taylor_bar ${CMAKE_CURRENT_SOURCE_DIR}/peer/pysph_taylor_bar/taylor_bar_cs.cpp)
target_link_libraries(sph_peer_taylor_bar PRIVATE cs_sph cs_warnings)
