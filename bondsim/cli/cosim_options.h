#pragma once
// `bondsim run`'s co-simulation options (docs/cosimulation.md):
//   --visual [NAME | HOST:PORT]   join a running `bondsim-visual serve` (no value: the
//                                 model's ipc server field, else a pipe named after the model)
//   --with-visual SCRIPT          start `bondsim-visual serve SCRIPT` for this run, over pipes
//     [--frames DIR --fps N --size WxH --view [HOST:]PORT --visual-option ARG...]   passed on to it
//   --exchange lockstep|streaming, --on-visual-loss stop|continue,
//   --visual-timeout S (connect and each reply), --window N (streaming)
//   --without-contacts            run a model that receives contacts with no visualizer
//                                 (refused otherwise: its contact forces would be zero)

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace bondsim::cli {

struct CosimArgs {
  bool visual_given = false;  // --visual was on the command line
  std::string visual;         // its value ("" = the model's default)
  std::string with_visual;    // SCRIPT
  std::string frames;
  double fps = 25.0;
  std::string size;
  std::string view;  // --view [HOST:]PORT: the visualizer's browser viewer
  std::vector<std::string> visual_options;
  std::string exchange = "lockstep";
  std::string on_loss = "stop";
  double timeout_s = 5.0;
  std::size_t window = 64;
  bool without_contacts = false;

  bool wanted() const { return visual_given || !with_visual.empty(); }
};

void add_cosim_options(CLI::App& sub, CosimArgs& args);

}  // namespace bondsim::cli
