# FEM reference solver micro-benchmarks: one explicit step of the
# seed case. Included by benchmarks/CMakeLists.txt when cs_fem exists; the
# source includes only deal.II-free headers, deal.II comes through cs_fem.
add_executable(bench_fem_step micro/bench_fem_step.cpp)
target_link_libraries(bench_fem_step PRIVATE cs_fem benchmark::benchmark cs_warnings)
target_compile_options(bench_fem_step PRIVATE -Wno-missing-braces)
target_compile_definitions(bench_fem_step PRIVATE CS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The contact audit: which penalty springs make the contact's energy error,
# watching the solver from outside as its contact observer.
add_library(cs_contact_audit audit/contact_audit.cpp)
target_include_directories(cs_contact_audit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/audit)
target_link_libraries(cs_contact_audit PUBLIC cs_fem PRIVATE cs_warnings)

# The FEM's energy error split into its terms (benchmarks/audit/; the
# energy_audit step of scripts/make_results.sh).
add_executable(fem_energy_audit audit/fem_energy_audit.cpp)
target_link_libraries(fem_energy_audit PRIVATE cs_contact_audit CLI11::CLI11 cs_warnings)
target_compile_options(fem_energy_audit PRIVATE -Wno-missing-braces)
target_compile_definitions(fem_energy_audit PRIVATE CS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
