// The `bondsim` program: bond-graph models simulated with SUNDIALS IDA.
#include <iostream>

#include "bondsim/cli/commands.h"
#include "diagnostics/source_error.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/multibody/builtins.h"

int main(int argc, char** argv) {
  CLI::App app{"bondsim: bond-graph models (text files) simulated as DAEs with SUNDIALS IDA"};
  app.require_subcommand(1);
  int exit_code = 0;
  // One line per subcommand (see commands.h).
  bondsim::cli::add_run_command(app, exit_code);
  bondsim::cli::add_check_command(app, exit_code);
  bondsim::cli::add_plot_command(app, exit_code);
  bondsim::cli::add_graph_command(app, exit_code);
  bondsim::cli::add_info_command(app, exit_code);
  bondsim::cli::add_sweep_command(app, exit_code);
  bondsim::cli::add_export_command(app, exit_code);
  bondsim::cli::add_import_command(app, exit_code);
  // The multibody library's mesh builtins (mesh_volume, mesh_com, mesh_inertia).
  bondsim::multibody::register_multibody_builtins(bondsim::graph::builtin_registry());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2 (README: exit codes), not
    // with CLI11's own code for its kind of error.
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const bondsim::SourceError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "bondsim: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
