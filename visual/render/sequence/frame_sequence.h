#pragma once
// Rendering a sequence of frames to PNG files frame_00000.png, frame_00001.png, ... in
// a folder: one Renderer (meshes uploaded once), one camera for the whole sequence
// (framing the union of all poses, so a moving robot never leaves the picture and the
// view does not jump), PNG encoding on the FrameWriter's threads.  Poses come in
// ready-made (viewer frame, one list per frame), so this knows nothing of kinematics.

#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "visual/image/frame_writer.h"
#include "visual/render/camera.h"
#include "visual/render/render_options.h"
#include "visual/scene/scene.h"

namespace bondsim::visual {

using BodyPoses = std::vector<Eigen::Isometry3d>;  // one per scene body, viewer frame

struct SequenceSettings {
  std::filesystem::path frames_dir;  // created if missing
  CameraOptions camera;
  RenderOptions render;              // show_floor_grid: the grid is placed under the union
  FrameWriterOptions writer;
};

struct SequenceReport {
  std::size_t frames = 0;
  double seconds = 0.0;  // wall time, rendering and writing
};

// "frame_00042.png"
std::string frame_file_name(std::size_t k);

// The union of the scene's bounds over every frame.
Eigen::AlignedBox3d sequence_bounds(const Scene& scene, std::span<const BodyPoses> frames);

// Renders and writes every frame; progress lines go to `progress` (null: quiet) about
// once a second and at the end.  Throws on a render or write failure; the frames
// written before it stay on disk (each one complete).
SequenceReport render_sequence(const Scene& scene, std::span<const BodyPoses> frames,
                               const SequenceSettings& settings, std::ostream* progress);

}  // namespace bondsim::visual
