// bondsim-visual: the paper's BondSimVisual as a command-line program.  Reads a scene
// script, builds the bodies, and answers per subcommand (see commands.h).

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "visual/cli/commands.h"
#include "diagnostics/source_error.h"

int main(int argc, char** argv) {
  namespace cli = bondsim::visual::cli;
  CLI::App app{"bondsim-visual: scene scripts, probes and off-screen rendering of multibody "
               "systems"};
  app.require_subcommand(1);
  cli::add_check_command(app);
  cli::add_probe_command(app);
  cli::add_contacts_command(app);
  cli::add_render_command(app);
  int exit_code = 0;  // set by subcommands that end with a status of their own
  cli::add_serve_command(app, exit_code);
  cli::add_view_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors: 2, as most command-line tools do
  } catch (const bondsim::SourceError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "bondsim-visual: error: " << e.what() << '\n';
    return 1;
  }
  return exit_code;
}
