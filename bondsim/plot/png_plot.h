#pragma once
// Draws a PlotSpec to a PNG file with PLplot's pngcairo device.

#include <filesystem>

#include "bondsim/plot/plot_spec.h"

namespace bondsim::plot {

struct PngSize {
  int width = 1200;
  int panel_height = 450;
};

// Throws std::runtime_error if the file cannot be written.
void write_png(const PlotSpec& spec, const std::filesystem::path& out, PngSize size = {});

}  // namespace bondsim::plot
