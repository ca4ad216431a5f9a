#include "visual/render/sequence/frame_sequence.h"

#include <chrono>
#include <cstdio>
#include <ostream>

#include "visual/render/renderer.h"
#include "visual/render/scene_bounds.h"

namespace bondsim::visual {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void report_progress(std::ostream& out, std::size_t done, std::size_t total, double seconds) {
  char line[128];
  std::snprintf(line, sizeof line, "render: %zu/%zu frames, %.1f frames/s", done, total,
                seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0);
  out << line << std::endl;  // flushed: a watcher sees progress as it happens
}

}  // namespace

std::string frame_file_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", k);
  return name;
}

Eigen::AlignedBox3d sequence_bounds(const Scene& scene, std::span<const BodyPoses> frames) {
  const SceneBounds bounds(scene);
  Eigen::AlignedBox3d box;
  for (const BodyPoses& poses : frames) bounds.extend(box, poses);
  return box;
}

SequenceReport render_sequence(const Scene& scene, std::span<const BodyPoses> frames,
                               const SequenceSettings& settings, std::ostream* progress) {
  const Clock::time_point start = Clock::now();
  std::filesystem::create_directories(settings.frames_dir);

  const Eigen::AlignedBox3d box = sequence_bounds(scene, frames);
  RenderOptions render_options = settings.render;
  if (render_options.show_floor_grid) render_options.floor_grid = floor_grid_below(box);
  const double aspect = static_cast<double>(render_options.width) / render_options.height;
  const Camera camera = frame_camera(bounding_sphere(box), settings.camera, aspect);

  Renderer renderer(scene, render_options);
  FrameWriter writer(settings.writer);
  Clock::time_point last_report = start;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    writer.submit(renderer.render(frames[k], camera), settings.frames_dir / frame_file_name(k));
    if (progress && seconds_since(last_report) >= 1.0) {
      report_progress(*progress, k + 1, frames.size(), seconds_since(start));
      last_report = Clock::now();
    }
  }
  writer.wait();
  SequenceReport report{frames.size(), seconds_since(start)};
  if (progress) report_progress(*progress, report.frames, frames.size(), report.seconds);
  return report;
}

}  // namespace bondsim::visual
