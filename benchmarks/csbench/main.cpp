// csbench — the ColdSprayBench harness (DESIGN.md, "Command line").
#include "commands.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  const cs::bench::MpiContext mpi;  // MPI only under mpirun (sweeps across ranks)
  CLI::App app{"ColdSprayBench: cold-spray particle impacts by SPH and FEM, compared", "csbench"};
  app.require_subcommand(1);
  cs::bench::add_check_command(app);
  cs::bench::add_hugoniot_command(app);
  cs::bench::add_materials_command(app);
  cs::bench::add_run_command(app);
  cs::bench::add_sweep_command(app, mpi);
  cs::bench::add_compare_command(app);
  cs::bench::add_measure_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "csbench: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
