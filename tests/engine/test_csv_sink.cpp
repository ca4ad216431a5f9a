// The CSV sink (bondsim/sinks/csv_sink.h): header, whole rows, numbers that read back to
// the same double, rows on disk while the run goes (before end()).
#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <cmath>
#include <limits>
#include <algorithm>
#include <random>

#include "bondsim/sinks/csv_sink.h"
#include "tests/engine/file_events.h"
#include "tests/engine/process.h"

using bondsim::sinks::CsvSink;
using namespace bondsim::test;

TEST(CsvSink, NumbersRoundTripExactly) {
  std::mt19937_64 rng(1);
  std::vector<double> values = {0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, -2.5e-310, 1e300, -7.25,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min()};
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    if (std::isfinite(d)) values.push_back(d);
  }
  for (double v : values) {
    std::string s;
    CsvSink::append_number(s, v);
    double back = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), back);
    ASSERT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << s;
    EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0) << s;  // bit for bit, sign of zero too
  }
  std::string s;
  CsvSink::append_number(s, 0.1);
  EXPECT_EQ(s, "0.1");  // the shortest form, not 0.10000000000000001
}

TEST(CsvSink, WritesHeaderAndRowsAndFlushesWhileRunning) {
  const auto file = scratch_dir() / "sink.csv";
  CsvSink sink(file, 0.05);
  bondsim::solve::RunHeader h;
  h.columns = {"x_m", "v_mps"};
  sink.begin(h);
  const double out[2] = {1.5, -2.0};
  bondsim::solve::Sample s;
  s.outputs = out;
  for (int i = 0; i < 3; ++i) {
    s.t = 0.25 * i;
    sink.sample(s);
  }
  // The background writer puts the rows on disk by itself, without end(): wait until
  // the header and three rows are there, then they must be exactly these.
  std::string text;
  ASSERT_TRUE(wait_for_file(file, [&](const std::string& now) {
    text = now;
    return std::count(now.begin(), now.end(), '\n') >= 4;
  })) << "the rows never reached the file; it holds '" << text << "'";
  EXPECT_EQ(text, "t_s,x_m,v_mps\n0,1.5,-2\n0.25,1.5,-2\n0.5,1.5,-2\n");
  s.t = 0.75;
  sink.sample(s);
  sink.end(bondsim::solve::RunEnd::Completed, 0.75);
  EXPECT_EQ(slurp(file), text + "0.75,1.5,-2\n");
  EXPECT_EQ(sink.rows(), 4u);
}

TEST(CsvSink, UnwritableFileIsAClearError) {
  try {
    CsvSink sink("/nonexistent-dir/out.csv");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create /nonexistent-dir/out.csv"), std::string::npos);
  }
}
