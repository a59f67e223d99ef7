# SPH micro-benchmarks: one solver step on the seed case.
add_executable(bench_sph_step micro/bench_sph_step.cpp)
target_link_libraries(bench_sph_step PRIVATE cs_sph benchmark::benchmark cs_warnings)
target_compile_definitions(bench_sph_step PRIVATE CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The peer comparison with PySPH's Taylor bar runs csbench on a deck
# (benchmarks/peer/pysph_taylor_bar/taylor_bar.toml); it needs no target of its own.
