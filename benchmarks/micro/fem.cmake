# FEM reference solver micro-benchmarks (issue 5): one explicit step of the
# seed case. Included by benchmarks/CMakeLists.txt when cs_fem exists; the
# source includes only deal.II-free headers, deal.II comes through cs_fem.
add_executable(bench_fem_step micro/bench_fem_step.cpp)
target_link_libraries(bench_fem_step PRIVATE cs_fem benchmark::benchmark cs_warnings)
target_compile_options(bench_fem_step PRIVATE -Wno-missing-braces)
target_compile_definitions(bench_fem_step PRIVATE CS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
