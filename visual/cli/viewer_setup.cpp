#include "visual/cli/viewer_setup.h"

#include <iostream>

#include "visual/render/floor_grid.h"

namespace bondsim::visual::cli {

ViewSetup viewer_setup_from(const ViewOptions& o, ViewMode mode, const Sphere& framing,
                            const Eigen::AlignedBox3d& grid_box) {
  const RenderOptions render = render_options_from(o);
  ViewSetup s;
  s.mode = mode;
  s.framing = framing;
  s.grid = floor_grid_below(grid_box);
  s.show_grid = render.show_floor_grid;
  s.camera = camera_options_from(o);
  s.background = render.background;
  return s;
}

ViewServerOptions viewer_server_options(const std::string& listen, const std::string& token, const std::string& who) {
  ViewServerOptions v;
  v.listen = listen;
  v.token = token;
  v.report = [who](const std::string& text) { std::cerr << who << ": " << text << std::endl; };
  return v;
}

}  // namespace bondsim::visual::cli
