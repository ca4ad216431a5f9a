// `bondsim-visual render` (visual/cli/cmd_render.cpp): one frame, a frame sequence from
// a trajectory CSV (frames equal to single renders at the same poses), progress on
// stderr, and errors as FILE:LINE:COL with a non-zero exit.

#include <gtest/gtest.h>

#include <fstream>

#include "support/run_command.h"
#include "visual/image/png_codec.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::visual::test;
namespace fs = std::filesystem;

namespace {

const std::string exe = BONDSIM_VISUAL_EXE;
const std::string robot = BONDSIM_SOURCE_DIR "/scripts/abb_irb1600_12.scn";
const std::string pendulum = BONDSIM_SOURCE_DIR "/scripts/impact_pendulum_v1.scn";

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST(RenderCli, OneFrameHasTheRequestedSize) {
  const bt::ScratchDir dir("cli_one");
  const auto r = bt::run_command(exe + " render " + pendulum + " --pose -30 --size 200x150 --no-aa --out " +
                                 (dir.path / "p.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const bv::Image image = bv::decode_png(bt::read_bytes(dir.path / "p.png"));
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 150);
  EXPECT_EQ(entries(dir.path), 1u);
}

TEST(RenderCli, SequenceFramesMatchSingleRendersAtTheSamePoses) {
  // 0.24 s at 25 fps: frames 0..5 ([0, 0.24) s).  Rows at t = 0, 0.08 and 0.2 give exact
  // joint values at frames 0, 2 and 5 (the last row holds the pose of 0.2 s); a pinned
  // camera (target and distance given) makes the sequence's framing and a single
  // frame's the same, so the bytes must agree.
  const bt::ScratchDir dir("cli_sequence");
  write_text(dir.path / "traj.csv",
             "t_s,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,tip_x_mm\n"
             "0,0,0,0,0,0,0,815\n"
             "0.08,30,10,-10,45,20,0,1\n"
             "0.2,-60,-30,20,90,-45,180,2\n"
             "0.24,-60,-30,20,90,-45,180,3\n");
  const std::string camera = " --azimuth 30 --elevation 20 --target 300,600,0 --distance 5000 --size 160x120";
  const auto r = bt::run_command(exe + " render " + robot + " --trajectory " + (dir.path / "traj.csv").string() +
                                 " --frames " + (dir.path / "frames").string() + camera);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("render: 6/6 frames"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(entries(dir.path / "frames"), 6u);  // frame_00000..5, no temporaries
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(fs::exists(dir.path / "frames" / ("frame_0000" + std::to_string(k) + ".png")));

  const std::vector<std::pair<int, std::string>> exact = {{0, "0,0,0,0,0,0"}, {2, "30,10,-10,45,20,0"},
                                                          {5, "-60,-30,20,90,-45,180"}};
  for (const auto& [k, pose] : exact) {
    const fs::path single = dir.path / ("single_" + std::to_string(k) + ".png");
    ASSERT_EQ(bt::run_command(exe + " render " + robot + " --pose " + pose + camera + " --out " + single.string()).exit_code, 0);
    EXPECT_EQ(bt::read_bytes(single), bt::read_bytes(dir.path / "frames" / ("frame_0000" + std::to_string(k) + ".png")))
        << "frame " << k;
  }
  // Frame 1 (t = 0.04) lies between rows: a different picture from frames 0 and 2.
  const auto f1 = bt::read_bytes(dir.path / "frames" / "frame_00001.png");
  EXPECT_NE(f1, bt::read_bytes(dir.path / "frames" / "frame_00000.png"));
  EXPECT_NE(f1, bt::read_bytes(dir.path / "frames" / "frame_00002.png"));
}

TEST(RenderCli, BadCsvIsALocatedErrorAndWritesNoFrames) {
  const bt::ScratchDir dir("cli_badcsv");
  const fs::path csv = dir.path / "traj.csv";
  write_text(csv, "t_s,q1_rad\n0,0\n0.04,zero\n");
  const auto r = bt::run_command(exe + " render " + pendulum + " --trajectory " + csv.string() + " --frames " +
                                 (dir.path / "frames").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.stderr_text, csv.string() + ":3:6: error: 'zero' is not a finite number, expected the value of q1_rad\n");
  EXPECT_FALSE(fs::exists(dir.path / "frames"));
}

TEST(RenderCli, ATrajectoryEndingAtTimeZeroHasNoFramesAndIsAnError) {
  const bt::ScratchDir dir("cli_instant");
  const fs::path csv = dir.path / "traj.csv";
  write_text(csv, "t_s,q1_rad\n0,0\n");
  const auto r = bt::run_command(exe + " render " + pendulum + " --trajectory " + csv.string() + " --frames " +
                                 (dir.path / "frames").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.stderr_text, "bondsim-visual: error: " + csv.string() +
                               ": found its last row at t = 0 s, expected a later time: the frames cover [0, t_last)\n");
  EXPECT_FALSE(fs::exists(dir.path / "frames"));
}

TEST(RenderCli, WrongUnitForAJointIsReportedAtItsColumn) {
  const bt::ScratchDir dir("cli_unit");
  const fs::path csv = dir.path / "traj.csv";
  write_text(csv, "t_s,q1_mm\n0,0\n");
  const auto r = bt::run_command(exe + " render " + pendulum + " --trajectory " + csv.string() + " --frames " +
                                 (dir.path / "frames").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.stderr_text, csv.string() + ":1:5: error: column 'q1_mm' is in mm but joint 1 is revolute, expected "
                                          "q1_rad or q1_deg\n");
}

TEST(RenderCli, OptionErrorsAreClear) {
  const bt::ScratchDir dir("cli_options");
  const std::string out = " --out " + (dir.path / "x.png").string();
  auto r = bt::run_command(exe + " render " + pendulum);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("expected --out FILE.png (one frame) or --trajectory FILE.csv --frames DIR"),
            std::string::npos) << r.stderr_text;
  r = bt::run_command(exe + " render " + pendulum + " --size 640by480" + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("--size: '640by480', expected WIDTHxHEIGHT"), std::string::npos) << r.stderr_text;
  r = bt::run_command(exe + " render " + pendulum + " --background 2,0,0" + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("expected r,g,b each in 0..1"), std::string::npos) << r.stderr_text;
  r = bt::run_command(exe + " render " + pendulum + " --pose 1,2" + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("--pose"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(entries(dir.path), 0u);  // no output for a failed command
}

TEST(RenderCli, AntiAliasingOptionsSelectTheMode) {
  // --no-aa is --aa none, --samples N is --aa msaa with N samples, and no option is the
  // default (--aa fxaa); the three modes give three different pictures.
  const bt::ScratchDir dir("cli_aa");
  const std::string base = exe + " render " + robot + " --pose 30,20,-20,45,60,10 --azimuth 30 --size 200x150";
  const auto png = [&](const std::string& options, const std::string& name) {
    const fs::path path = dir.path / (name + ".png");
    const auto r = bt::run_command(base + options + " --out " + path.string());
    EXPECT_EQ(r.exit_code, 0) << options << ": " << r.stderr_text;
    return bt::read_bytes(path);
  };
  const auto none = png(" --aa none", "none"), fxaa = png(" --aa fxaa", "fxaa"), msaa = png(" --aa msaa", "msaa");
  EXPECT_EQ(png(" --no-aa", "no_aa"), none);
  EXPECT_EQ(png("", "default"), fxaa);
  EXPECT_EQ(png(" --samples 4", "samples4"), msaa);
  EXPECT_EQ(png(" --aa msaa --samples 1", "samples1"), none);  // one sample: no multisampling
  EXPECT_NE(none, fxaa);
  EXPECT_NE(none, msaa);
  EXPECT_NE(fxaa, msaa);

  auto r = bt::run_command(base + " --aa fxaa --samples 4 --out " + (dir.path / "x.png").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("--samples: given with --aa fxaa, expected --aa msaa"), std::string::npos)
      << r.stderr_text;
  r = bt::run_command(base + " --aa smooth --out " + (dir.path / "x.png").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.stderr_text.find("--aa"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(fs::exists(dir.path / "x.png"));
}

TEST(RenderCli, UnwritableOutputIsReportedNotAHalfFile) {
  const bt::ScratchDir dir("cli_unwritable");
  const auto r = bt::run_command(exe + " render " + pendulum + " --out " + (dir.path / "missing" / "x.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("missing/x.png"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(entries(dir.path), 0u);
}
