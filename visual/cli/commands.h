#pragma once
// The subcommands of `bondsim-visual`, one file each (cmd_<name>.cpp).  Each adds its
// subcommand to the program with a callback that does the work; a callback reports
// failure by throwing (main.cpp prints what() on stderr and exits 1), so every
// subcommand has the same error behaviour.  To add one: write cmd_<name>.cpp with
// add_<name>_command, declare it here, call it from main.cpp, list the file in
// CMakeLists.txt.

#include <CLI/CLI.hpp>

namespace bondsim::visual::cli {

void add_check_command(CLI::App& app);   // cmd_check.cpp: print the model
void add_probe_command(CLI::App& app);   // cmd_probe.cpp: probe coordinates at a pose
void add_contacts_command(CLI::App& app);  // cmd_contacts.cpp: contact points at a pose
void add_render_command(CLI::App& app);  // cmd_render.cpp (visual-render): PNG frames
// cmd_serve.cpp (cosim): the co-simulation server; its exit status goes to exit_code.
void add_serve_command(CLI::App& app, int& exit_code);
// cmd_view.cpp: a finished run replayed in the browser viewer.
void add_view_command(CLI::App& app, int& exit_code);

}  // namespace bondsim::visual::cli
