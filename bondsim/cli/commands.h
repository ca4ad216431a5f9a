#pragma once
// The `bondsim` program's subcommands.  Each add_*_command adds its subcommand to the
// app; when CLI11 selects it, its callback runs the command and stores the process exit
// status in `exit_code`.  Register a new subcommand with one line in main.cpp.

#include <CLI/CLI.hpp>

namespace bondsim::cli {

void add_run_command(CLI::App& app, int& exit_code);    // cmd_run.cpp
void add_check_command(CLI::App& app, int& exit_code);  // cmd_check.cpp
void add_plot_command(CLI::App& app, int& exit_code);   // cmd_plot.cpp
void add_graph_command(CLI::App& app, int& exit_code);  // cmd_graph.cpp (engine front end)
void add_info_command(CLI::App& app, int& exit_code);   // cmd_info.cpp (multibody)
void add_sweep_command(CLI::App& app, int& exit_code);  // cmd_sweep.cpp (many runs)
void add_export_command(CLI::App& app, int& exit_code); // cmd_export.cpp (FMI)
void add_import_command(CLI::App& app, int& exit_code); // cmd_import.cpp (URDF)

// Shared by the subcommands that load a model: --lib DIR and --set path=value.
struct ModelArgs {
  std::string model;
  std::vector<std::string> libs;
  std::vector<std::string> sets;
};
void add_model_args(CLI::App& sub, ModelArgs& args);

}  // namespace bondsim::cli
