#include "visual/serve/frame_pipeline.h"

#include <exception>
#include <memory>
#include <stdexcept>

#include "visual/render/renderer.h"

namespace bondsim::visual {

FramePipeline::FramePipeline(const Scene& scene, FramePipelineSettings settings)
    : settings_(std::move(settings)), writer_(settings_.writer) {
  if (settings_.queue_capacity < 1) throw std::invalid_argument("frame pipeline: queue capacity must be >= 1");
  thread_ = std::thread([this, &scene] { run(scene); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return started_; });
  if (!error_.empty()) {
    const std::string why = error_;
    lock.unlock();
    thread_.join();
    throw std::runtime_error(why);
  }
}

FramePipeline::~FramePipeline() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  // writer_'s destructor writes what it still holds.
}

void FramePipeline::throw_if_failed_locked() const {
  if (!error_.empty()) throw std::runtime_error(error_);
}

void FramePipeline::submit(BodyPoses poses, std::filesystem::path path) {
  std::unique_lock lock(mutex_);
  throw_if_failed_locked();
  changed_.wait(lock, [this] { return queue_.size() < settings_.queue_capacity || !error_.empty(); });
  throw_if_failed_locked();
  queue_.push_back(Job{std::move(poses), std::move(path)});
  lock.unlock();
  changed_.notify_all();
}

void FramePipeline::drain() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || !error_.empty(); });
    throw_if_failed_locked();
  }
  // The render thread is idle, so nothing is being submitted to the writer meanwhile.
  try {
    writer_.wait();
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    if (error_.empty()) error_ = e.what();
    throw std::runtime_error(error_);
  }
}

std::size_t FramePipeline::frames_written() const { return writer_.frames_written(); }

void FramePipeline::run(const Scene& scene) {
  std::unique_ptr<Renderer> renderer;
  try {
    renderer = std::make_unique<Renderer>(scene, settings_.render);
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    error_ = std::string("cannot render frames: ") + e.what();
  }
  {
    std::lock_guard lock(mutex_);
    started_ = true;
  }
  changed_.notify_all();
  if (!renderer) return;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;  // stopping with nothing left
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    changed_.notify_all();
    std::string failure;
    try {
      writer_.submit(renderer->render(job.poses, settings_.camera), job.path);
    } catch (const std::exception& e) {
      failure = "frame " + job.path.string() + ": " + e.what();
    }
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
      if (!failure.empty() && error_.empty()) error_ = failure;
      if (!error_.empty()) queue_.clear();  // the run reports the failure; later frames are not drawn
    }
    changed_.notify_all();
  }
}

}  // namespace bondsim::visual
