#include "visual/image/frame_writer.h"

#include "visual/image/atomic_file.h"

namespace bondsim::visual {

FrameWriter::FrameWriter(FrameWriterOptions options) : options_(std::move(options)) {
  if (options_.threads < 1) throw std::invalid_argument("FrameWriter needs at least one thread");
  if (options_.queue_capacity < 1) throw std::invalid_argument("FrameWriter queue capacity must be >= 1");
  workers_.reserve(static_cast<std::size_t>(options_.threads));
  for (int i = 0; i < options_.threads; ++i) workers_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  queue_not_empty_.notify_all();
  for (auto& worker : workers_) worker.join();
}

void FrameWriter::throw_if_failed_locked() const {
  if (failures_ == 0) return;
  std::string message = first_error_;
  if (failures_ > 1) message += " (and " + std::to_string(failures_ - 1) + " more frames failed)";
  throw FrameWriteError(message);
}

void FrameWriter::submit(Image image, std::filesystem::path path) {
  std::unique_lock lock(mutex_);
  throw_if_failed_locked();
  queue_not_full_.wait(lock, [this] { return queue_.size() < options_.queue_capacity || failures_ > 0; });
  throw_if_failed_locked();
  queue_.push_back(Job{std::move(image), std::move(path)});
  if (queue_.size() > max_queued_) max_queued_ = queue_.size();
  lock.unlock();
  queue_not_empty_.notify_one();
}

void FrameWriter::wait() {
  std::unique_lock lock(mutex_);
  all_done_.wait(lock, [this] { return queue_.empty() && in_progress_ == 0; });
  throw_if_failed_locked();
}

void FrameWriter::work() {
  for (;;) {
    std::unique_lock lock(mutex_);
    queue_not_empty_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, and nothing left to write
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++in_progress_;
    lock.unlock();
    queue_not_full_.notify_one();

    std::string error;
    std::size_t size = 0;
    try {
      const std::vector<std::uint8_t> png = encode_png(job.image, options_.png);
      write_file_atomically(job.path, png);
      size = png.size();
    } catch (const FileWriteError& e) {
      error = e.what();  // names the path already
    } catch (const std::exception& e) {
      error = job.path.string() + ": " + e.what();
    }

    lock.lock();
    --in_progress_;
    if (error.empty()) {
      ++frames_written_;
      bytes_written_ += size;
    } else {
      if (failures_ == 0) first_error_ = error;
      ++failures_;
    }
    const bool idle = queue_.empty() && in_progress_ == 0;
    lock.unlock();
    if (!error.empty()) queue_not_full_.notify_all();  // wake a blocked submit() to report it
    if (idle) all_done_.notify_all();
  }
}

std::size_t FrameWriter::frames_written() const {
  std::lock_guard lock(mutex_);
  return frames_written_;
}
std::size_t FrameWriter::bytes_written() const {
  std::lock_guard lock(mutex_);
  return bytes_written_;
}
std::size_t FrameWriter::max_queued() const {
  std::lock_guard lock(mutex_);
  return max_queued_;
}

}  // namespace bondsim::visual
