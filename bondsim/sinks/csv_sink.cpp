#include "bondsim/sinks/csv_sink.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace bondsim::sinks {

namespace {
constexpr std::size_t kWakeBytes = 1 << 20;  // write early when this much is pending
}

CsvSink::CsvSink(std::filesystem::path file, double flush_interval_s)
    : file_(std::move(file)), interval_(flush_interval_s) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot create " + file_.string() + ": " + std::strerror(errno));
  pending_.reserve(kWakeBytes + 4096);
  writing_.reserve(kWakeBytes + 4096);
  thread_ = std::thread([this] { flusher(); });
}

CsvSink::~CsvSink() {
  stop_flusher();
  if (fd_ >= 0) {
    try {
      write_all(pending_);
    } catch (...) {  // a destructor must not throw; end() reports write errors
    }
    ::close(fd_);
  }
}

void CsvSink::append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void CsvSink::begin(const solve::RunHeader& header) {
  row_ = "t_s";
  for (const std::string& c : header.columns) {
    row_ += ',';
    row_ += c;
  }
  row_ += '\n';
  std::lock_guard lock(mutex_);
  pending_ += row_;
}

void CsvSink::sample(const solve::Sample& s) {
  row_.clear();
  append_number(row_, s.t);
  for (double v : s.outputs) {
    row_ += ',';
    append_number(row_, v);
  }
  row_ += '\n';
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    if (!error_.empty()) throw std::runtime_error(error_);
    pending_ += row_;
    wake = pending_.size() >= kWakeBytes;
  }
  if (wake) wake_.notify_one();
  ++rows_;
}

void CsvSink::end(solve::RunEnd, double) {
  stop_flusher();
  check_error();
  std::string rest;
  {
    std::lock_guard lock(mutex_);
    rest.swap(pending_);
  }
  write_all(rest);
}

void CsvSink::flusher() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, interval_, [this] { return stop_ || pending_.size() >= kWakeBytes; });
    if (pending_.empty()) continue;
    writing_.swap(pending_);
    lock.unlock();
    try {
      write_all(writing_);
      writing_.clear();
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      return;
    }
    lock.lock();
  }
}

void CsvSink::stop_flusher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void CsvSink::check_error() {
  std::lock_guard lock(mutex_);
  if (!error_.empty()) throw std::runtime_error(error_);
}

void CsvSink::write_all(const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace bondsim::sinks
