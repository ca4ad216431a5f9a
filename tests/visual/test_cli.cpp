// The `bondsim-visual` program itself, run as a user runs it: check and probe on the
// paper's scripts, probe values against the DH reference, warnings, error text with
// FILE:LINE:COL and exit codes (0 ok, 1 bad script or input, 2 bad usage).

#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>
#include <sstream>
#include <sys/wait.h>

#include "tests/support/irb1600_dh.h"
#include "tests/visual/run_visual_cli.h"
#include "tests/visual/script_files.h"
#include "tests/visual/temp_dir.h"

namespace bt = bondsim::testing;
namespace fs = std::filesystem;

namespace {

using Outcome = bt::CliOutcome;

Outcome run(const std::vector<std::string>& args, const std::string& env = "BONDSIM_PARTS=") {
  return bt::run_visual_cli(args, env);
}

std::string script(const std::string& name) { return bt::paper_script(name).string(); }

Eigen::Vector3d parse_probe_line(const std::string& line, std::string& name) {
  std::istringstream in(line);
  Eigen::Vector3d v;
  in >> name >> v.x() >> v.y() >> v.z();
  return v;
}

}  // namespace

TEST(Cli, ProbeV1AtAPose) {
  const Outcome r = run({"probe", script("impact_pendulum_v1.scn"), "--pose", "-10"});
  EXPECT_EQ(r.code, 0) << r.err;
  // 1000 sin 10 deg = 173.648177666930, 1000 cos 10 deg = 984.807753012208.
  EXPECT_EQ(r.out, "Point1 173.648177667 984.807753012 0.000000000\n");
  EXPECT_EQ(r.err, "");
}

TEST(Cli, ProbeIrb1600DefaultPoseIsTheInitialPose) {
  const Outcome r = run({"probe", script("abb_irb1600_12.scn")});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "Point1 815.000000000 0.000000000 961.500000000\n");
}

TEST(Cli, ProbeIrb1600MatchesDhAtThePapersFinalPose) {
  const Outcome r = run({"probe", script("abb_irb1600_12.scn"), "--pose", "-180,-60,-40,-180,-115,-180"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::string name;
  const Eigen::Vector3d p = parse_probe_line(r.out, name);
  EXPECT_EQ(name, "Point1");
  constexpr double d = std::numbers::pi / 180;
  const Eigen::Vector3d dh = bt::irb1600_tip({-180 * d, -60 * d, -40 * d, -180 * d, -115 * d, -180 * d});
  // Printed to 9 decimals: rounding 5e-10 mm plus the kinematics' 1e-12.
  EXPECT_LT((p - dh).cwiseAbs().maxCoeff(), 1e-9) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(Cli, ProbePosesFileGivesEachPoseInTurn) {
  bt::TempDir d;
  const fs::path poses = d.write("poses.txt", "-10\n\n0\n");
  Outcome r = run({"probe", script("impact_pendulum_v1.scn"), "--poses", poses.string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "Point1 173.648177667 984.807753012 0.000000000\nPoint1 0.000000000 1000.000000000 0.000000000\n");
  const fs::path bad = d.write("bad.txt", "-10\n1,2\n");
  r = run({"probe", script("impact_pendulum_v1.scn"), "--poses", bad.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "bondsim-visual: error: " + bad.string() +
                       ":2: --pose: 2 joint values, expected 1 (one per joint of Impact_Pendulum)\n");
}

TEST(Cli, PoseBeyondALimitWarnsButStillAnswers) {
  const Outcome r = run({"probe", script("abb_irb1600_12.scn"), "--pose=0,140,0,0,0,0"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, script("abb_irb1600_12.scn") + ": warning: joint 2 at 140 deg is beyond its limit of +-136 deg\n");
  EXPECT_EQ(r.out.rfind("Point1 ", 0), 0u);
}

TEST(Cli, CheckPrintsTheModel) {
  const Outcome r = run({"check", script("impact_pendulum_v1.scn")});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "script " + script("impact_pendulum_v1.scn") + "\n"
            "system Impact_Pendulum: 2 bodies, 1 joint, 0 parts, 1 probe, 288 triangles\n"
            "  model frame in the viewer frame: origin (0, 0, 0) mm, axes x (0, -1, 0) y (1, 0, 0) z (0, 0, 1)\n"
            "joints\n"
            "  1 revolute about z, frame at (0, 0, 0) mm in body 0, initial 0 deg, limit none\n"
            "bodies\n"
            "  0 Impact_Pendulum: 5 meshes, 108 triangles, color 0.91 0 0\n"
            "  1 Impact_Pendulum#1: 3 meshes, 180 triangles, color 0 0.6 0.6\n"
            "parts\n"
            "probes\n"
            "  Point1: in body 1 (Impact_Pendulum#1) at (0, 1000, 0) mm, reported in body 0 (Impact_Pendulum)\n");
  EXPECT_EQ(r.err, "");
}

TEST(Cli, CheckAndProbeAJointTree) {
  bt::TempDir d;
  const auto file = d.write("hand.scn",
                            "Robot Hand\n  Joint 1 (shift z 100) revolute z\n"
                            "  Joint 2 (shift y 20) prismatic y\n  Joint 3 (shift y -20) prismatic y on 1\n;\n"
                            "Probe F2 Hand#2; Probe F3 Hand#3;\n");
  const Outcome c = run({"check", file.string()});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("  3 prismatic along y, frame at (0, -20, 0) mm in body 1, initial 0 mm"), std::string::npos)
      << c.out;
  // Joint 1 at 90 deg turns both fingers: +y goes to -x.
  const Outcome p = run({"probe", file.string(), "--pose", "90,5,-7"});
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(p.out, "F2 -25.000000000 0.000000000 100.000000000\nF3 27.000000000 0.000000000 100.000000000\n");
}

TEST(Cli, MimicJointsTakeNoPoseValue) {
  bt::TempDir d;
  const auto file = d.write("grip.scn",
                            "Robot Grip\n  Joint 1 (shift z 100) revolute z\n"
                            "  Joint 2 (shift y 20) prismatic y\n"
                            "  Joint 3 (shift y -20) prismatic y on 1 follows 2 times -1 plus 3\n"
                            "  initial (0 4)\n;\nProbe F2 Grip#2; Probe F3 Grip#3;\n");
  const Outcome c = run({"check", file.string()});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("system Grip: 4 bodies, 3 joints (2 independent), 0 parts, 2 probes"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("  3 prismatic along y, frame at (0, -20, 0) mm in body 1, follows joint 2 times -1 plus 3 mm, "
                       "initial -1 mm, limit none\n"),
            std::string::npos)
      << c.out;
  // Two values: joint 3 slides to -5 + 3 = -2 mm when joint 2 is at 5 mm.
  const Outcome p = run({"probe", file.string(), "--pose", "90,5"});
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(p.out, "F2 -25.000000000 0.000000000 100.000000000\nF3 22.000000000 0.000000000 100.000000000\n");
  const Outcome initial = run({"probe", file.string()});
  EXPECT_EQ(initial.out, "F2 0.000000000 24.000000000 100.000000000\nF3 0.000000000 -21.000000000 100.000000000\n");
  const Outcome three = run({"probe", file.string(), "--pose", "90,5,1"});
  EXPECT_EQ(three.code, 1);
  EXPECT_NE(three.err.find("--pose: 3 joint values, expected 2 (one per independent joint of Grip; joint 3 follows "
                           "joint 2)"),
            std::string::npos)
      << three.err;
}

TEST(Cli, CheckListsThePartsWithTriangleCounts) {
  const Outcome r = run({"check", script("abb_irb1600_12.scn")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("system ABB_IRB1600_12: 7 bodies, 6 joints, 7 parts, 1 probe, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  2 revolute about y, frame at (150, 0, 486.5) mm in body 1, initial 0 deg, limit +-136 deg\n"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  5 ABB_IRB1600_12#5: 1 mesh, "), std::string::npos);
  EXPECT_NE(r.out.find(" triangles, color 1 1 1\n"), std::string::npos);  // 1.1 clamped
  // "  IRB1600_X-120_m2004_rev0_01-1_Body0: 1234 triangles, scale 1, /.../....stl"
  int parts = 0;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const std::string head = "  IRB1600_X-120_m2004_rev0_01-";
    if (line.rfind(head, 0) != 0) continue;
    const std::size_t colon = line.find(": ");
    ASSERT_NE(colon, std::string::npos) << line;
    std::istringstream rest(line.substr(colon + 2));
    long triangles = 0;
    std::string word, scale_word, scale, path;
    rest >> triangles >> word >> scale_word >> scale >> path;
    EXPECT_GT(triangles, 0) << line;
    EXPECT_EQ(word + " " + scale_word + " " + scale, "triangles, scale 1,") << line;
    EXPECT_EQ(path.substr(path.size() - 4), ".stl") << line;
    EXPECT_TRUE(fs::exists(path)) << line;
    ++parts;
  }
  EXPECT_EQ(parts, 7) << r.out;
}

TEST(Cli, ScriptErrorsGiveFileLineColumnAndExit1) {
  bt::TempDir d;
  const fs::path bad = d.write("bad.scn", "Project P Joint 1 revolute z;\ncube A 1 1 1;\nSet P#2 add A;\n");
  Outcome r = run({"probe", bad.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, bad.string() + ":3:5: error: body 'P#2' beyond the joints, expected P or P#1 (the system has 1 joint)\n");
  EXPECT_EQ(r.out, "");
  const fs::path syntax = d.write("syntax.scn", "Project P;\n  cube A 1 2 3\n");
  r = run({"check", syntax.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, syntax.string() + ":3:1: error: end of file, expected ';' to end the cube statement begun at 2:3\n");
}

TEST(Cli, MissingScriptAndMissingPart) {
  bt::TempDir d;
  const std::string none = (d.path() / "none.scn").string();
  Outcome r = run({"check", none});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, none + ": error: cannot open the file (No such file or directory), expected a readable scene script\n");
  const fs::path s = d.write("s.scn", "Robot R;\nPart Nowhere;\n");
  r = run({"check", s.string(), "--parts", (d.path() / "p1").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind(s.string() + ":2:6: error: part 'Nowhere' not found", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("  note: searched " + (d.path() / "p1").string() + " (no such folder)\n"), std::string::npos) << r.err;
}

TEST(Cli, PartsOptionFindsParts) {
  bt::TempDir d;
  const fs::path s = d.write("s.scn", "Robot R;\nPart Tri;\nSet R add Tri; Render R;\n");
  d.write("lib/Tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Outcome r = run({"check", s.string(), "--parts", (d.path() / "lib").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("  Tri: 1 triangle, scale 1, " + (d.path() / "lib/Tri.obj").string() + "\n"), std::string::npos) << r.out;
  // The same through BONDSIM_PARTS.
  const Outcome e = run({"check", s.string()}, "BONDSIM_PARTS=" + bt::shell_quoted((d.path() / "lib").string()));
  EXPECT_EQ(e.code, 0) << e.err;
}

TEST(Cli, BadPoseValues) {
  Outcome r = run({"probe", script("impact_pendulum_v1.scn"), "--pose", "1,2"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "bondsim-visual: error: --pose: 2 joint values, expected 1 (one per joint of Impact_Pendulum)\n");
  r = run({"probe", script("impact_pendulum_v1.scn"), "--pose", "ten"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "bondsim-visual: error: --pose: value 1 'ten', expected a decimal number (values separated by ',')\n");
}

TEST(Cli, UsageErrorsExit2) {
  EXPECT_EQ(run({}).code, 2);
  EXPECT_EQ(run({"probe"}).code, 2);
  EXPECT_EQ(run({"frobnicate", script("impact_pendulum_v1.scn")}).code, 2);
  const Outcome help = run({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("probe"), std::string::npos);
}
