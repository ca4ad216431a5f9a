// `bondsim-visual serve --frames` fed by an in-process client (ipc::Client): the
// threads of a live co-simulation at work together, the server's listener answering,
// the render thread drawing, the PNG encoder threads writing.  In the normal build it
// checks the frames; in a ThreadSanitizer tree (.ci/build tsan test_serve_frames
// bondsim-visual) both this process and the server are instrumented, and a data race
// makes the server exit non-zero.

#include <gtest/gtest.h>

#include <cmath>

#include "ipc/session/client.h"
#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;
using std::chrono::milliseconds;

TEST(ServeFrames, EveryFrameOfALiveSessionIsWrittenByTheThreadsTogether) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("frames");
  auto serve = ct::start_serve(d, "serve", {ct::project_path("scripts/abb_irb1600_12.scn"), "--pipe", pipe,
                                            "--frames", d / "frames", "--size", "32x24", "--encoder-threads", "2"});
  bondsim::ipc::ClientOptions o;
  for (int i = 1; i <= 6; ++i) o.signals.push_back({"q" + std::to_string(i) + "_rad", "rad"});
  o.probes = {"Point1"};
  o.connect_timeout = milliseconds(30000);
  o.reply_timeout = milliseconds(60000);  // a sanitized server is slow; only a fault may end the wait
  {
    bondsim::ipc::Client c = bondsim::ipc::Client::connect(bondsim::ipc::parse_endpoint(pipe), o);
    // 2 s of simulated time, a STATE every 10 ms: frames at 0, 0.04, ..., 1.96 s.
    for (std::uint64_t seq = 1; seq <= 200; ++seq) {
      const double t = 0.01 * static_cast<double>(seq - 1);
      std::vector<double> q(6);
      for (std::size_t j = 0; j < 6; ++j) q[j] = 0.2 * std::sin(t + static_cast<double>(j));
      const auto r = c.exchange(seq, t, q);
      ASSERT_EQ(r.points.size(), 1u);
    }
    c.bye();
  }
  EXPECT_EQ(serve->exit_code(milliseconds(120000)), 0) << serve->err();
  EXPECT_EQ(ct::count_frames(d / "frames"), 50u) << serve->err();
  EXPECT_EQ(serve->err().find("ThreadSanitizer"), std::string::npos) << serve->err();
}
