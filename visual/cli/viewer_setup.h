#pragma once
// What `serve --view` and `view --trajectory` share: the page's defaults from the render
// command's camera and image options (so the page and the frames of the same options
// show the same picture), and the viewer's server options.

#include <Eigen/Geometry>
#include <string>

#include "visual/cli/view_options.h"
#include "visual/render/scene_bounds.h"
#include "visual/view/view_messages.h"
#include "visual/view/view_server.h"

namespace bondsim::visual::cli {

// `framing`: what the default camera fits; `grid_box`: what the floor grid lies under.
ViewSetup viewer_setup_from(const ViewOptions& o, ViewMode mode, const Sphere& framing,
                            const Eigen::AlignedBox3d& grid_box);

// --view [HOST:]PORT, the token, reports on stderr prefixed with `who` ("bondsim-visual serve").
ViewServerOptions viewer_server_options(const std::string& listen, const std::string& token, const std::string& who);

}  // namespace bondsim::visual::cli
