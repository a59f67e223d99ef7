// Subcommands of csbench; each file cmd_<name>.cpp registers one on the app.
// A subcommand's callback throws on failure; main() prints the one-line reason
// and exits non-zero.
#pragma once

#include <CLI/CLI.hpp>

#include "mpi_context.hpp"

namespace cs::bench {

void add_check_command(CLI::App& app);
void add_hugoniot_command(CLI::App& app);
void add_materials_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app, const MpiContext& mpi);
void add_compare_command(CLI::App& app);

}  // namespace cs::bench
