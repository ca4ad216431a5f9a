// `bondsim-visual render SCRIPT ...`: off-screen frames of a scene script.
//   one frame:  render SCRIPT [--pose v1,...] --out FILE.png [--size WxH]
//   a sequence: render SCRIPT --trajectory FILE.csv --frames DIR [--fps N]
// plus camera, background, grid, anti-aliasing and PNG options (docs/rendering.md).
// This file only maps the command line onto visual/render (renderer, camera, frame
// sequence) and the scene's kinematics.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "visual/cli/commands.h"
#include "visual/cli/scene_options.h"
#include "visual/image/atomic_file.h"
#include "visual/image/png_codec.h"
#include "visual/render/renderer.h"
#include "visual/render/scene_bounds.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/render/sequence/trajectory_csv.h"
#include "visual/scene/kinematics.h"
#include "visual/script/diagnostic.h"

namespace bondsim::visual::cli {
namespace {

struct RenderCommandOptions {
  SceneOptions scene;
  std::string pose;
  std::string out;
  std::string trajectory;
  std::string frames;
  double fps = 25.0;
  std::string size = "640x480";
  double azimuth = 0.0;
  double elevation = 0.0;
  double distance = 0.0;  // 0: fit the scene
  std::string target;
  double fov = 30.0;
  std::string background;
  bool grid = false;
  int samples = 4;
  bool no_aa = false;
  bool no_cull = false;
  bool per_pixel = false;
  int png_level = 1;
  int encoder_threads = FrameWriterOptions{}.threads;
  int gl_threads = -1;  // -1: llvmpipe's default
};

void parse_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  std::size_t used_w = 0, used_h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    width = std::stoi(text.substr(0, x), &used_w);
    height = std::stoi(text.substr(x + 1), &used_h);
  } catch (const std::exception&) {
    used_w = 0;
  }
  if (x == std::string::npos || used_w != x || used_h != text.size() - x - 1 || width < 1 || height < 1 ||
      width > 16384 || height > 16384)
    throw std::runtime_error("--size: '" + text + "', expected WIDTHxHEIGHT such as 640x480 (1..16384 each)");
}

Eigen::Vector3d parse_vector3(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_value_list(text, option);
  if (v.size() != 3)
    throw std::runtime_error(option + ": " + std::to_string(v.size()) + " values, expected 3 (x,y,z)");
  return {v[0], v[1], v[2]};
}

RenderOptions render_options_from(const RenderCommandOptions& o) {
  RenderOptions r;
  parse_size(o.size, r.width, r.height);
  r.samples = o.no_aa ? 1 : o.samples;
  r.cull_back_faces = !o.no_cull;
  r.lighting = o.per_pixel ? Lighting::PerPixel : Lighting::PerVertex;
  r.show_floor_grid = o.grid;
  if (!o.background.empty()) {
    const Eigen::Vector3d c = parse_vector3(o.background, "--background");
    if ((c.array() < 0.0).any() || (c.array() > 1.0).any())
      throw std::runtime_error("--background: '" + o.background + "', expected r,g,b each in 0..1");
    r.background = c.cast<float>();
  }
  return r;
}

CameraOptions camera_options_from(const RenderCommandOptions& o) {
  CameraOptions c;
  c.azimuth_deg = o.azimuth;
  c.elevation_deg = o.elevation;
  if (o.distance > 0.0) c.distance_mm = o.distance;
  if (!o.target.empty()) c.target_mm = parse_vector3(o.target, "--target");
  c.fov_y_deg = o.fov;
  return c;
}

// Body frames in the viewer frame: the system transform, then the kinematic chain.
BodyPoses viewer_poses(const Scene& scene, const Pose& pose) {
  BodyPoses poses = body_frames(scene, pose);
  for (Eigen::Isometry3d& p : poses) p = scene.system * p;
  return poses;
}

void render_one_frame(const Scene& scene, const RenderCommandOptions& o) {
  const Pose pose = pose_or_throw(scene, o.pose);
  const BodyPoses poses = viewer_poses(scene, pose);
  RenderOptions options = render_options_from(o);
  const Eigen::AlignedBox3d box = SceneBounds(scene).at(poses);
  if (options.show_floor_grid) options.floor_grid = floor_grid_below(box);
  const Camera camera = frame_camera(bounding_sphere(box), camera_options_from(o),
                                     static_cast<double>(options.width) / options.height);
  Renderer renderer(scene, options);
  PngOptions png;
  png.compression_level = o.png_level;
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
  std::vector<JointType> joint_types;
  for (const Joint& j : scene.joints) joint_types.push_back(j.type);
  Trajectory trajectory;
  try {
    trajectory = load_trajectory_csv(o.trajectory, joint_types);
  } catch (const TrajectoryCsvError& e) {
    // Reported like a script error: the located line alone, exit status 1.
    throw ScriptError(SourceLoc{e.file, static_cast<int>(e.line), static_cast<int>(e.column)}, e.message);
  }
  if (!(o.fps > 0.0)) throw std::runtime_error("--fps: expected a positive number of frames per second");
  const std::size_t count = frame_count(std::max(trajectory.end_time(), 0.0), o.fps);

  std::vector<Pose> joint_values;
  std::vector<BodyPoses> frames;
  joint_values.reserve(count);
  frames.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::vector<double> q = trajectory.at(frame_time(k, o.fps));
    joint_values.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
    frames.push_back(viewer_poses(scene, joint_values.back()));
  }
  warn_limits_once(scene, joint_values);

  SequenceSettings settings;
  settings.frames_dir = o.frames;
  settings.camera = camera_options_from(o);
  settings.render = render_options_from(o);
  settings.writer.threads = o.encoder_threads;
  settings.writer.png.compression_level = o.png_level;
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
  sub->add_option("--size", o->size, "image size (default 640x480)")->type_name("WxH");
  sub->add_option("--azimuth", o->azimuth, "camera azimuth about the viewer's y axis, degrees (default 0)");
  sub->add_option("--elevation", o->elevation, "camera elevation above the target, degrees (default 0)");
  sub->add_option("--distance", o->distance, "camera distance from the target, mm (default: fit the scene)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--target", o->target, "point looked at, viewer frame, mm (default: the scene's centre)")
      ->type_name("X,Y,Z");
  sub->add_option("--fov", o->fov, "vertical field of view, degrees (default 30)")->check(CLI::Range(1.0, 179.0));
  sub->add_option("--background", o->background, "background colour, each 0..1 (default 0.32,0.34,0.43)")
      ->type_name("R,G,B");
  sub->add_flag("--grid", o->grid, "draw a floor grid just below the scene");
  CLI::Option* samples =
      sub->add_option("--samples", o->samples, "anti-aliasing samples per pixel (default 4; 1 = off)")
          ->check(CLI::Range(1, 64));
  sub->add_flag("--no-aa", o->no_aa, "turn anti-aliasing off (same as --samples 1)")->excludes(samples);
  sub->add_flag("--no-cull", o->no_cull, "draw back faces too (for meshes with inconsistent winding)");
  sub->add_flag("--per-pixel-lighting", o->per_pixel, "light per pixel (Phong) instead of per vertex: slower");
  sub->add_option("--png-level", o->png_level, "zlib level 0..9 (default 1: fast)")->check(CLI::Range(0, 9));
  CLI::Option* encoders = sub->add_option("--encoder-threads", o->encoder_threads,
                                          "PNG encoder threads for --frames (default 2)")
                              ->check(CLI::Range(1, 64));
  sub->add_option("--gl-threads", o->gl_threads,
                  "llvmpipe rasteriser threads (sets LP_NUM_THREADS; default: llvmpipe's, one per core)")
      ->check(CLI::Range(0, 64));

  out->excludes(trajectory);
  pose->excludes(trajectory);
  trajectory->needs(frames);
  frames->needs(trajectory);
  fps->needs(trajectory);
  encoders->needs(trajectory);

  sub->callback([o, out, trajectory] {
    if (!*out && !*trajectory)
      throw std::runtime_error("render: nothing to do, expected --out FILE.png (one frame) or "
                               "--trajectory FILE.csv --frames DIR (a sequence)");
    // llvmpipe reads this when the first context is made, which is below.
    if (o->gl_threads >= 0) ::setenv("LP_NUM_THREADS", std::to_string(o->gl_threads).c_str(), 1);
    const Scene scene = load_scene_or_throw(o->scene);
    if (*out)
      render_one_frame(scene, *o);
    else
      render_frame_sequence(scene, *o);
  });
}

}  // namespace bondsim::visual::cli
