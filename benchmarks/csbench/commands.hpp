// Subcommands of csbench; each file cmd_<name>.cpp registers one on the app.
// A subcommand's callback throws on failure; main() prints the one-line reason
// and exits non-zero.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "mpi_context.hpp"

namespace cs::bench {

/// --set section.key=value (repeatable): deck overrides, validated like the deck.
inline void add_set_option(CLI::App* cmd, std::vector<std::string>& overrides) {
  cmd->add_option("--set", overrides, "override a deck value, e.g. --set cohesion.traction=\"10 MPa\" (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

/// --checkpoint-every "20 ns": simulated time between run checkpoints [s];
/// empty gives 0 (none).
double parse_checkpoint_interval(const std::string& text);

void add_check_command(CLI::App& app);
void add_hugoniot_command(CLI::App& app);
void add_materials_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app, const MpiContext& mpi);
void add_compare_command(CLI::App& app);

}  // namespace cs::bench
