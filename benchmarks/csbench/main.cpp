// csbench — the ColdSprayBench harness (DESIGN.md, "Command line").
#include "commands.hpp"

#include "cs/io/result_record.hpp"

#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  const cs::bench::MpiContext mpi;  // MPI only under mpirun (sweeps across ranks)
  CLI::App app{"ColdSprayBench: cold-spray particle impacts by SPH and FEM, compared", "csbench"};
  app.set_version_flag("--version", std::string("csbench ") + cs::io::csbench_version());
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
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every error in one line, the same form as a deck's (no usage dump).
    std::cerr << "csbench: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "csbench: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
