// Subcommands of csbench; each file cmd_<name>.cpp registers one on the app.
// A subcommand's callback throws on failure; main() prints the one-line reason
// and exits non-zero.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cs/mat/material_params.hpp"
#include "mpi_context.hpp"

namespace cs::bench {

/// --set section.key=value (repeatable): deck overrides, validated like the deck.
inline void add_set_option(CLI::App* cmd, std::vector<std::string>& overrides) {
  cmd->add_option("--set", overrides, "override a deck value, e.g. --set cohesion.traction=\"10 MPa\" (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

/// --force and --checkpoint-every, the same for `run` and `sweep`.
inline void add_limit_and_checkpoint_options(CLI::App* cmd, bool& force, std::string& checkpoint_every) {
  cmd->add_flag("--force", force, "run beyond the memory, work and disk limits");
  cmd->add_option("--checkpoint-every", checkpoint_every,
                  "simulated time between checkpoints, e.g. \"20 ns\" (DIR.partial/checkpoint.h5); "
                  "run again, a killed run continues from its last one");
}

/// --checkpoint-every "20 ns": simulated time between run checkpoints [s];
/// empty gives 0 (none).
double parse_checkpoint_interval(const std::string& text);

void add_check_command(CLI::App& app);
void add_hugoniot_command(CLI::App& app);
void add_materials_command(CLI::App& app);
/// Prints a material's parameters (`check`, `materials --deck`).
void print_material(const char* role, const mat::MaterialParams& m, double T0);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app, const MpiContext& mpi);
void add_compare_command(CLI::App& app);
void add_measure_command(CLI::App& app);

}  // namespace cs::bench
