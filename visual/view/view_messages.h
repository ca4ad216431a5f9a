#pragma once
// The viewer's WebSocket messages (docs/viewer.md has the layouts).  From the server:
//   1. the scene, as text: JSON naming the bodies (colour, drawn or not, vertex and
//      triangle counts), probes, contact pairs, the default camera, framing and grid;
//   2. the geometry, binary: every drawn body's mesh (float32 positions and normals,
//      uint32 indices) and the floor grid's line vertices, in the JSON's order;
//   3. poses, binary, as often as the display takes them: time, real-time factor,
//      joint values, each body's frame, probe points and contact arrows.
// From the browser (replay only): {"t": SECONDS}, the time whose pose it wants.
// Binary numbers are little-endian; a pose message is 64 bytes of header, then
// 8 bytes per joint, 48 per body, 12 per probe and 32 per contact point.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "visual/render/camera.h"
#include "visual/render/floor_grid.h"
#include "visual/render/scene_bounds.h"
#include "visual/scene/scene.h"
#include "visual/view/view_frame.h"

namespace bondsim::visual {

enum class ViewMode { Live, Replay };

// What the page starts from: the command's camera and image options, with exactly the
// renderer's meaning, and what its default camera frames.
struct ViewSetup {
  ViewMode mode = ViewMode::Live;
  Sphere framing;                 // the default camera fits this (frame_camera)
  FloorGrid grid;                 // where the floor grid lies (floor_grid_below)
  bool show_grid = false;
  CameraOptions camera;
  Eigen::Vector3f background{0.32f, 0.34f, 0.43f};
  double t_begin = 0.0, t_end = 0.0;  // replay: the trajectory's time range
};

// What a pose message carries besides the frame.
struct PoseStamp {
  double t = 0.0;                 // simulated time, s
  double real_time_factor = 0.0;  // simulated over wall time of the session; NaN unknown
  double states = 0.0;            // STATEs answered in the session (live); 0 in replay
  double session = 0.0;           // 1, 2, ... (live); 0 in replay
  double published_ms = 0.0;      // wall clock (ms since the epoch) the STATE came; NaN in replay
};

constexpr std::uint32_t kGeometryMessage = 1;
constexpr std::uint32_t kPoseMessage = 2;
constexpr std::size_t kPoseHeaderBytes = 64;

std::string encode_scene_description(const Scene& scene, const ViewSetup& setup);
std::string encode_scene_geometry(const Scene& scene, const FloorGrid& grid);
std::string encode_pose(const ViewFrame& frame, const PoseStamp& stamp);

// A browser's request: the time of {"t": SECONDS}; nullopt for anything else.
std::optional<double> decode_time_request(std::string_view text);

}  // namespace bondsim::visual
