// `bondsim-visual render SCRIPT ...`: off-screen frames of a scene script.
//   one frame:  render SCRIPT [--pose v1,...] --out FILE.png [--size WxH]
//   a sequence: render SCRIPT --trajectory FILE.csv --frames DIR [--fps N]
// plus camera, background, grid, anti-aliasing and PNG options (docs/rendering.md).
// This file only maps the command line onto visual/render (renderer, camera, frame
// sequence) and the scene's kinematics.

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "visual/cli/commands.h"
#include "visual/cli/number_format.h"
#include "visual/cli/scene_options.h"
#include "visual/cli/view_options.h"
#include "visual/image/atomic_file.h"
#include "visual/image/png_codec.h"
#include "visual/render/renderer.h"
#include "visual/render/scene_bounds.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/render/sequence/trajectory_csv.h"
#include "visual/scene/kinematics.h"
#include "diagnostics/source_error.h"

namespace bondsim::visual::cli {
namespace {

struct RenderCommandOptions {
  SceneOptions scene;
  std::string pose;
  std::string out;
  std::string trajectory;
  std::string frames;
  double fps = 25.0;
  ViewOptions view;
};

void render_one_frame(const Scene& scene, const RenderCommandOptions& o) {
  const Pose pose = pose_or_throw(scene, o.pose);
  const BodyPoses poses = viewer_body_poses(scene, pose);
  RenderOptions options = render_options_from(o.view);
  const Eigen::AlignedBox3d box = SceneBounds(scene).at(poses);
  if (options.show_floor_grid) options.floor_grid = floor_grid_below(box);
  const Camera camera = frame_camera(bounding_sphere(box), camera_options_from(o.view),
                                     static_cast<double>(options.width) / options.height);
  Renderer renderer(scene, options);
  PngOptions png;
  png.compression_level = o.view.png_level;
  write_file_atomically(o.out, encode_png(renderer.render(poses, camera), png));
  std::cerr << "render: wrote " << o.out << " (" << options.width << "x" << options.height << ")\n";
}

// Warns once per joint whose trajectory goes beyond its limit (at its farthest value),
// rather than once per frame.
void warn_limits_once(const Scene& scene, const std::vector<Pose>& poses) {
  if (poses.empty()) return;
  Pose farthest = poses.front();
  for (const Pose& p : poses)
    for (Eigen::Index j = 0; j < p.size(); ++j)
      if (std::abs(p[j]) > std::abs(farthest[j])) farthest[j] = p[j];
  for (const std::string& v : limit_violations(scene, farthest))
    std::cerr << scene.source_file << ": warning: " << v << " (at its farthest in the trajectory)\n";
}

void render_frame_sequence(const Scene& scene, const RenderCommandOptions& o) {
  const std::vector<JointType> joint_types = pose_joint_types(scene);
  Trajectory trajectory;
  try {
    trajectory = load_trajectory_csv(o.trajectory, joint_types);
  } catch (const TrajectoryCsvError& e) {
    // Reported like a script error: the located line alone, exit status 1.
    throw SourceError(SourceLoc{e.file, static_cast<int>(e.line), static_cast<int>(e.column)}, e.message);
  }
  if (!(o.fps > 0.0)) throw std::runtime_error("--fps: expected a positive number of frames per second");
  const std::size_t count = frame_count(std::max(trajectory.end_time(), 0.0), o.fps);
  if (count == 0)
    throw std::runtime_error(o.trajectory + ": found its last row at t = " + short_number(trajectory.end_time()) +
                             " s, expected a later time: the frames cover [0, t_last)");

  std::vector<Pose> joint_values;
  std::vector<BodyPoses> frames;
  joint_values.reserve(count);
  frames.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::vector<double> q = trajectory.at(frame_time(k, o.fps));
    joint_values.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
    frames.push_back(viewer_body_poses(scene, joint_values.back()));
  }
  warn_limits_once(scene, joint_values);

  SequenceSettings settings;
  settings.frames_dir = o.frames;
  settings.camera = camera_options_from(o.view);
  settings.render = render_options_from(o.view);
  settings.writer = writer_options_from(o.view);
  render_sequence(scene, frames, settings, &std::cerr);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "render the scene off-screen to PNG: one frame (--out) or a sequence (--trajectory, --frames)");
  add_scene_options(*sub, o->scene);
  CLI::Option* pose = sub->add_option("--pose", o->pose,
                                      "joint values v1,v2,... in script units (degrees, mm) for --out; "
                                      "default: the script's initial values")
                          ->type_name("V1,V2,...");
  CLI::Option* out = sub->add_option("--out", o->out, "write one frame to this PNG file")->type_name("FILE.png");
  CLI::Option* trajectory =
      sub->add_option("--trajectory", o->trajectory, "CSV of t_s and q1_rad, q2_rad, ... (or _deg, _mm) columns")
          ->type_name("FILE.csv");
  CLI::Option* frames =
      sub->add_option("--frames", o->frames, "folder for frame_00000.png, ... (created if missing)")->type_name("DIR");
  CLI::Option* fps = sub->add_option("--fps", o->fps, "frames per second of simulated time (default 25)");
  const ViewOptionHandles view = add_view_options(*sub, o->view);

  out->excludes(trajectory);
  pose->excludes(trajectory);
  trajectory->needs(frames);
  frames->needs(trajectory);
  fps->needs(trajectory);
  view.encoder_threads->needs(trajectory);

  sub->callback([o, out, trajectory] {
    if (!*out && !*trajectory)
      throw std::runtime_error("render: nothing to do, expected --out FILE.png (one frame) or "
                               "--trajectory FILE.csv --frames DIR (a sequence)");
    // llvmpipe reads this when the first context is made, which is below.
    apply_gl_threads(o->view);
    const Scene scene = load_scene_or_throw(o->scene);
    if (*out)
      render_one_frame(scene, *o);
    else
      render_frame_sequence(scene, *o);
  });
}

}  // namespace bondsim::visual::cli
