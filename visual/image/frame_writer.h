#pragma once
// Encodes frames to PNG and writes them on worker threads, so that the thread that
// renders never waits for zlib.  The queue is bounded: submit() blocks while it is
// full, which keeps memory flat when encoding is slower than rendering.  Files are
// written atomically (atomic_file.h).  The first failure is kept and reported by the
// next submit() or wait(); frames queued before it are still written.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "visual/image/image.h"
#include "visual/image/png_codec.h"

namespace bondsim::visual {

struct FrameWriterOptions {
  // Encoder threads.  Two measured ~40 % more frames/s than one for 640x480 on the
  // 2-core machine here (zlib, ~2.7 ms a frame, is slower than a frame's rendering).
  int threads = 2;
  std::size_t queue_capacity = 4;  // frames waiting, beyond those being encoded
  PngOptions png;
};

struct FrameWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class FrameWriter {
 public:
  explicit FrameWriter(FrameWriterOptions options = {});
  ~FrameWriter();  // writes what is queued, then joins; never throws
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues `image` for `path`; blocks while the queue is full.  Throws
  // FrameWriteError if an earlier frame failed (that frame's path and reason).
  void submit(Image image, std::filesystem::path path);
  // Returns once every submitted frame is on disk; throws the first failure.
  void wait();

  std::size_t frames_written() const;
  std::size_t bytes_written() const;
  std::size_t max_queued() const;  // high-water mark of the queue, for tests and tuning

 private:
  struct Job {
    Image image;
    std::filesystem::path path;
  };
  void work();
  void throw_if_failed_locked() const;

  const FrameWriterOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable queue_not_full_;
  std::condition_variable queue_not_empty_;
  std::condition_variable all_done_;
  std::deque<Job> queue_;
  std::size_t in_progress_ = 0;
  std::size_t frames_written_ = 0;
  std::size_t bytes_written_ = 0;
  std::size_t max_queued_ = 0;
  std::string first_error_;
  std::size_t failures_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace bondsim::visual
