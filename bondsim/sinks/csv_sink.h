#pragma once
// Streams a run's output rows to a CSV file while the run goes:
//   t_s,<column>,<column>,...
// Values in full double precision (the shortest text that reads back to the same
// double).  Rows are formatted whole and appended to a buffer that a background thread
// writes out every flush interval (0.1 s of wall time), so a killed run leaves only
// complete rows on disk and loses at most the rows of the last interval; end() writes
// the rest.  (A write of one batch of rows is a single write(2) on a regular file; only
// a SIGKILL landing inside that system call, a window of microseconds every 0.1 s,
// could cut a batch at a page boundary.)

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "bondsim/solve/observer.h"

namespace bondsim::sinks {

class CsvSink : public solve::Observer {
 public:
  // Creates (truncates) the file; throws std::runtime_error if it cannot.
  explicit CsvSink(std::filesystem::path file, double flush_interval_s = 0.1);
  ~CsvSink() override;
  CsvSink(const CsvSink&) = delete;
  CsvSink& operator=(const CsvSink&) = delete;

  bool needs_state() const override { return false; }
  void begin(const solve::RunHeader& header) override;
  void sample(const solve::Sample& s) override;
  void end(solve::RunEnd how, double t_reached) override;

  std::size_t rows() const { return rows_; }
  const std::filesystem::path& file() const { return file_; }

  // Appends one formatted value (shortest round-trip form) to out.
  static void append_number(std::string& out, double v);

 private:
  void flusher();
  void write_all(const std::string& data);
  void stop_flusher();
  void check_error();

  std::filesystem::path file_;
  int fd_ = -1;
  std::chrono::duration<double> interval_;
  std::size_t rows_ = 0;
  std::string row_;  // scratch for the row being formatted

  std::mutex mutex_;  // guards pending_, stop_, error_
  std::condition_variable wake_;
  std::string pending_;
  std::string writing_;  // the batch being written; swapped with pending_, so both
                         // keep their capacity (no page faults for fresh buffers)
  bool stop_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace bondsim::sinks
