// CSV streaming through the real `bondsim run`: a run killed with SIGKILL leaves whole
// rows, but for a last one the kill may cut; SIGINT and SIGTERM stop it cleanly with a message and a non-zero exit.
#include <gtest/gtest.h>

#include <cctype>
#include <charconv>

#include "tests/engine/file_events.h"
#include "tests/engine/process.h"

using namespace bondsim::test;

namespace {

const std::string kExe = BONDSIM_EXE;
const std::string kModel = std::string(BONDSIM_ENGINE_MODELS) + "/msd_forced.bgm";

// A run long enough never to finish by itself, with rows at a high rate.  A file left
// under the name (scratch_dir() is per process id, and ids come round again on a busy
// machine) is removed first, so the waits below see only this run's rows.
Child start_long_run(const std::filesystem::path& csv, const std::string& tag) {
  std::filesystem::remove(csv);
  return spawn({kExe, "run", kModel, "--t-end", "1e7", "--output-interval", "1e-4", "--out",
                csv.string()},
               tag);
}

// Waits until the file holds at least `rows` newline characters.
void wait_for_rows(const std::filesystem::path& csv, std::size_t rows) {
  ASSERT_TRUE(wait_for_file(csv, [&](const std::string& s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')) >= rows;
  })) << "fewer than " << rows << " rows ever appeared in " << csv;
}

// Every line ends with a newline, has 4 fields, each a number that reads back whole.
std::size_t check_complete_rows(const std::string& text) {
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the file ends inside a row";
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,x_m,v_mps,P_in_W");
  std::size_t rows = 0;
  double last_t = -1;
  while (std::getline(in, line)) {
    std::size_t fields = 0, start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      const std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double v = 0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      EXPECT_TRUE(r.ec == std::errc() && r.ptr == cell.data() + cell.size()) << "bad cell '" << cell << "'";
      if (fields == 0) {
        EXPECT_GT(v, last_t);
        last_t = v;
      }
      ++fields;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    EXPECT_EQ(fields, 4u) << "row " << rows << ": " << line;
    ++rows;
  }
  return rows;
}

}  // namespace

TEST(CsvStreaming, SigkillLeavesOnlyCompleteRows) {
  const auto csv = scratch_dir() / "killed.csv";
  const Child c = start_long_run(csv, "killed");
  wait_for_rows(csv, 2000);
  ::kill(c.pid, SIGKILL);
  const Finished f = wait_for(c);
  EXPECT_EQ(f.signal, SIGKILL);
  // Linux stops a write() at a page boundary once SIGKILL is pending (the pages copied so
  // far stay), so a kill in the middle of a flush can cut the last row: every row before
  // it is whole, and the cut one is the start of a row.  Nothing can promise more.
  std::string text = slurp(csv);
  if (!text.empty() && text.back() != '\n') {
    const std::size_t cut = text.rfind('\n');
    ASSERT_NE(cut, std::string::npos);
    const std::string tail = text.substr(cut + 1);
    for (char ch : tail) EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == ',' || ch == '-' || ch == 'e' || ch == '+') << "cut row '" << tail << "'";
    text.resize(cut + 1);
  }
  const std::size_t rows = check_complete_rows(text);
  EXPECT_GE(rows, 1999u);
}

TEST(CsvStreaming, SigintAndSigtermStopCleanlyWithAMessage) {
  for (int sig : {SIGINT, SIGTERM}) {
    const auto csv = scratch_dir() / ("stopped" + std::to_string(sig) + ".csv");
    const Child c = start_long_run(csv, "stopped" + std::to_string(sig));
    wait_for_rows(csv, 500);
    ::kill(c.pid, sig);
    const Finished f = wait_for(c);
    EXPECT_EQ(f.exit_code, 128 + sig) << f.err;
    EXPECT_NE(f.err.find(sig == SIGINT ? "interrupted by SIGINT at t = " : "interrupted by SIGTERM at t = "),
              std::string::npos)
        << f.err;
    const std::size_t rows = check_complete_rows(slurp(csv));
    // The message counts exactly the rows on disk: everything was flushed at the stop.
    EXPECT_NE(f.err.find("; " + std::to_string(rows) + " rows written to " + csv.string()),
              std::string::npos)
        << f.err << " (file has " << rows << " rows)";
  }
}
