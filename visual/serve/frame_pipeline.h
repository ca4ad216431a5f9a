#pragma once
// Frames of a live co-simulation rendered off the thread that answers the dynamics: the
// session thread computes the body poses of a due frame (microseconds) and queues them;
// a render thread of our own owns the Renderer (an OSMesa context is used by one thread)
// and hands the images to a FrameWriter, whose threads encode the PNGs.  So a STATE is
// answered without waiting for a frame to be drawn, unless the queue is full (then the
// session waits: memory stays bounded and no frame is dropped).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "visual/image/frame_writer.h"
#include "visual/render/camera.h"
#include "visual/render/render_options.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/scene/scene.h"

namespace bondsim::visual {

struct FramePipelineSettings {
  RenderOptions render;
  Camera camera;
  FrameWriterOptions writer;
  std::size_t queue_capacity = 4;  // frames waiting to be rendered
};

class FramePipeline {
 public:
  // Starts the render thread and waits until its Renderer exists; throws what creating
  // it threw (no OpenGL context, bad options).  `scene` must outlive the pipeline.
  FramePipeline(const Scene& scene, FramePipelineSettings settings);
  ~FramePipeline();  // renders and writes what is queued, then joins; never throws
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Queues one frame; blocks while the queue is full.  Throws std::runtime_error with
  // the first failure (render or write) once one happened.
  void submit(BodyPoses poses, std::filesystem::path path);
  // Returns once every submitted frame is on disk; throws the first failure.
  void drain();
  std::size_t frames_written() const;  // since construction

 private:
  struct Job {
    BodyPoses poses;
    std::filesystem::path path;
  };
  void run(const Scene& scene);
  void throw_if_failed_locked() const;

  FramePipelineSettings settings_;
  FrameWriter writer_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false;      // the render thread holds a job
  bool started_ = false;   // the Renderer exists (or failed)
  bool stopping_ = false;
  std::string error_;      // the first failure
  std::thread thread_;
};

}  // namespace bondsim::visual
