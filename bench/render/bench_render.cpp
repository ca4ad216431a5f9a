// Frames per second of the renderer on the Table 4 robot along Eq. 3 (625 frames at
// 25 fps = 25 s), 640x480: render only and render + PNG, with 4x MSAA, with the
// post-process anti-aliasing (fxaa) and without anti-aliasing, plus ablations (PNG on the render thread; no back-face culling;
// per-pixel lighting).
// Each mode is run --repeats times; the table shows medians.  --export DIR writes the
// same scene, poses and camera for the VTK baseline (vtk_baseline.py); run.sh runs both.
//
// Timing covers the frame loop only (the Renderer and its uploaded meshes are made
// before, as a co-simulation does once), after a few warm-up frames.  Wall time is the
// figure of merit; process CPU time (all threads: llvmpipe's, the encoders') is shown
// too, because on a shared machine it says what the work costs when wall time is noisy.

#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/render/eq3_motion.h"
#include "bench/render/vtk_export.h"
#include "visual/image/atomic_file.h"
#include "visual/image/frame_writer.h"
#include "visual/image/png_codec.h"
#include "visual/render/renderer.h"
#include "visual/render/scene_bounds.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace fs = std::filesystem;

namespace {

enum class Png { None, WriterThreads, SameThread };

struct Mode {
  std::string name;
  bv::AntiAliasing aa;
  int samples;  // with Multisample
  Png png;
  bool cull;
  bv::Lighting lighting = bv::Lighting::PerVertex;
};

struct Sample {
  double wall_s;
  double cpu_s;
};

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Sample run_mode(const bv::Scene& scene, const std::vector<bv::BodyPoses>& frames, const bv::Camera& camera,
                const bv::RenderOptions& base, const Mode& mode, const fs::path& out_dir, int encoder_threads) {
  bv::RenderOptions options = base;
  options.anti_aliasing = mode.aa;
  options.samples = mode.samples;
  options.cull_back_faces = mode.cull;
  options.lighting = mode.lighting;
  bv::Renderer renderer(scene, options);
  bv::Image image;
  for (std::size_t k = 0; k < std::min<std::size_t>(5, frames.size()); ++k) renderer.render_into(frames[k], camera, image);

  bv::FrameWriterOptions writer_options;
  writer_options.threads = encoder_threads;
  std::unique_ptr<bv::FrameWriter> writer;
  if (mode.png == Png::WriterThreads) writer = std::make_unique<bv::FrameWriter>(writer_options);

  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const fs::path path = out_dir / bv::frame_file_name(k);
    switch (mode.png) {
      case Png::None:
        renderer.render_into(frames[k], camera, image);
        break;
      case Png::WriterThreads:
        writer->submit(renderer.render(frames[k], camera), path);
        break;
      case Png::SameThread:
        renderer.render_into(frames[k], camera, image);
        bv::write_file_atomically(path, bv::encode_png(image));
        break;
    }
  }
  if (writer) writer->wait();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Sample{wall, process_cpu_seconds() - cpu_start};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_render: renderer frames per second on the IRB 1600 along Eq. 3"};
  std::string script = BONDSIM_SOURCE_DIR "/scripts/abb_irb1600_12.scn";
  std::vector<std::string> parts;
  int frame_total = 625;
  double fps = 25.0;
  int width = 640, height = 480;
  int repeats = 5;
  int encoder_threads = bv::FrameWriterOptions{}.threads;
  bool no_malloc_tuning = false;
  std::string out_dir = "bench-render-frames";
  std::string export_dir, json_path, only, mode_list;
  app.add_option("--script", script, "scene script");
  app.add_option("--parts", parts, "extra part folders");
  app.add_option("--frames", frame_total, "frames (default 625: 25 s at 25 fps)")->check(CLI::PositiveNumber);
  app.add_option("--fps", fps, "frames per simulated second (default 25)")->check(CLI::PositiveNumber);
  app.add_option("--width", width)->check(CLI::Range(1, 16384));
  app.add_option("--height", height)->check(CLI::Range(1, 16384));
  app.add_option("--repeats", repeats, "repetitions per mode (median reported)")->check(CLI::PositiveNumber);
  app.add_option("--encoder-threads", encoder_threads, "PNG encoder threads")->check(CLI::Range(1, 64));
  app.add_flag("--no-malloc-tuning", no_malloc_tuning, "leave glibc's trim/mmap thresholds alone");
  app.add_option("--out-dir", out_dir, "folder for the PNG frames (overwritten)");
  app.add_option("--export", export_dir, "write scene, poses and camera for vtk_baseline.py here");
  app.add_option("--json", json_path, "write the results as JSON here");
  app.add_option("--only", only, "run only modes whose name contains this");
  app.add_option("--modes", mode_list, "run only these modes: exact names separated by ';'");
  CLI11_PARSE(app, argc, argv);

  try {
    bv::BuildOptions build;
    for (const auto& d : parts) build.part_dirs.emplace_back(d);
    const bv::Scene scene = bv::load_scene(script, build);
    if (scene.joints.size() != 6) throw std::runtime_error(script + ": expected the 6-joint robot of Table 4");

    std::vector<bv::BodyPoses> frames;
    for (int k = 0; k < frame_total; ++k) {
      bv::BodyPoses poses = bv::body_frames(scene, bondsim::bench::eq3_pose(k / fps));
      for (auto& p : poses) p = scene.system * p;
      frames.push_back(std::move(poses));
    }
    bv::RenderOptions base;
    base.width = width;
    base.height = height;
    base.keep_freed_memory = !no_malloc_tuning;
    bv::CameraOptions camera_options;
    camera_options.azimuth_deg = 30.0;
    camera_options.elevation_deg = 20.0;
    const bv::Camera camera = bv::frame_camera(bv::bounding_sphere(bv::sequence_bounds(scene, frames)),
                                               camera_options, static_cast<double>(width) / height);
    if (!export_dir.empty()) bondsim::bench::export_for_vtk(export_dir, scene, frames, camera, base);
    fs::create_directories(out_dir);

    constexpr auto none = bv::AntiAliasing::None, fxaa = bv::AntiAliasing::PostProcess,
                   msaa = bv::AntiAliasing::Multisample;
    const std::vector<Mode> modes = {
        {"render, 4x AA", msaa, 4, Png::None, true},
        {"render, fxaa", fxaa, 1, Png::None, true},
        {"render, no AA", none, 1, Png::None, true},
        {"render+PNG, 4x AA", msaa, 4, Png::WriterThreads, true},
        {"render+PNG, fxaa", fxaa, 1, Png::WriterThreads, true},
        {"render+PNG, no AA", none, 1, Png::WriterThreads, true},
        {"render+PNG same thread, 4x AA", msaa, 4, Png::SameThread, true},
        {"render, 4x AA, no culling", msaa, 4, Png::None, false},
        {"render, no AA, no culling", none, 1, Png::None, false},
        {"render, no AA, per-pixel lighting", none, 1, Png::None, true, bv::Lighting::PerPixel},
    };
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::size_t triangles = 0;
    std::string gl;
    {
      bv::Renderer probe(scene, base);
      triangles = probe.triangle_count();
      gl = probe.gl_renderer();
    }
    std::cout << "scene " << script << ": " << triangles << " triangles, " << frame_total << " frames "
              << width << "x" << height << ", " << repeats << " repeats\n"
              << "GL " << gl << ", LP_NUM_THREADS=" << (lp ? lp : "(unset)") << ", malloc tuning "
              << (no_malloc_tuning ? "off" : "on") << ", encoder threads " << encoder_threads << "\n";
    std::printf("%-32s %12s %12s %14s\n", "mode", "frames/s", "ms/frame", "CPU ms/frame");
    nlohmann::json results = nlohmann::json::array();
    for (const Mode& mode : modes) {
      if (!only.empty() && mode.name.find(only) == std::string::npos) continue;
      if (!mode_list.empty() && (";" + mode_list + ";").find(";" + mode.name + ";") == std::string::npos) continue;
      std::vector<double> rates, cpu;
      for (int r = 0; r < repeats; ++r) {
        const Sample s = run_mode(scene, frames, camera, base, mode, out_dir, encoder_threads);
        rates.push_back(frame_total / s.wall_s);
        cpu.push_back(1e3 * s.cpu_s / frame_total);
        std::fprintf(stderr, "  %s: repeat %d/%d %.1f frames/s\n", mode.name.c_str(), r + 1, repeats, rates.back());
      }
      const double rate = median(rates);
      std::printf("%-32s %12.1f %12.2f %14.2f\n", mode.name.c_str(), rate, 1e3 / rate, median(cpu));
      std::fflush(stdout);
      results.push_back({{"mode", mode.name}, {"fps_median", rate}, {"fps_all", rates}, {"cpu_ms_per_frame", median(cpu)}});
    }
    if (!json_path.empty()) {
      nlohmann::json j = {{"renderer", "bondsim"},
                          {"gl", gl},
                          {"triangles", triangles},
                          {"frames", frame_total},
                          {"width", width},
                          {"height", height},
                          {"lp_num_threads", lp ? lp : ""},
                          {"malloc_tuning", !no_malloc_tuning},
                          {"results", results}};
      std::ofstream(json_path) << j.dump(2) << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_render: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
