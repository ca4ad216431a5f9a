// `bondsim-visual contacts` run as a user runs it: the line format, the values on the
// V1 contact scene against the closed form (test_contacts_pendulum.cpp derives it), and
// the errors: an unknown body, a body with no geometry, an open part.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <sys/wait.h>

#include "geometry/meshfile/write_stl.h"
#include "tests/geometry/test_meshes.h"
#include "tests/visual/run_visual_cli.h"
#include "tests/visual/script_files.h"
#include "tests/visual/temp_dir.h"

namespace bt = bondsim::testing;
namespace fs = std::filesystem;

namespace {

using Outcome = bt::CliOutcome;

Outcome run(const std::vector<std::string>& args) {
  return bt::run_visual_cli(args);
}

struct Line {
  std::string name;
  double d = 0;
  double v[9] = {};
};

std::vector<Line> lines(const std::string& out) {
  std::vector<Line> result;
  std::istringstream in(out);
  std::string text;
  while (std::getline(in, text)) {
    std::istringstream words(text);
    Line l;
    words >> l.name >> l.d;
    for (double& x : l.v) words >> x;
    EXPECT_TRUE(words && words.peek() == EOF) << text;
    result.push_back(l);
  }
  return result;
}

std::string contact_script() { return bt::paper_script("impact_pendulum_v1_contact.scn").string(); }

}  // namespace

TEST(CliContacts, OneLinePerPointAgainstTheClosedForm) {
  for (const double deg : {-5.0, -9.0, -9.5, -10.0}) {
    const Outcome r = run({"contacts", contact_script(), "--pose", std::to_string(deg)});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto ls = lines(r.out);
    ASSERT_EQ(ls.size(), 1u) << r.out;
    const double q = deg * std::numbers::pi / 180;
    const double d = 173.648 - (-1000 * std::sin(q) + 10.84 * std::cos(q));
    EXPECT_EQ(ls[0].name, "Tip");
    // Printed with 9 decimals.  Separated: 1e-6 covers the query (8.8e-9) and the
    // rounding; penetrating: the separating translation's 5e-4 mm and normal tilt 0.05
    // (test_contacts_pendulum.cpp states the measurements).
    EXPECT_NEAR(ls[0].d, d, d > 0 ? 1e-6 : 5e-4) << deg;
    EXPECT_NEAR(ls[0].v[3], 173.648, 1e-6);                // on the ground's face
    EXPECT_NEAR(ls[0].v[6], 1.0, d > 0 ? 1e-4 : 0.05);     // normal +x, rod to ground
  }
}

TEST(CliContacts, DefaultPoseAndNoContactStatements) {
  // The initial pose (q = 0): the rod hangs along +y, the hub at the pivot is nearest.
  Outcome r = run({"contacts", contact_script()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 1u);
  EXPECT_NEAR(ls[0].d, 173.648 - 12.0, 1e-6);  // the hub's radius is 12 mm
  // A script with no Contact statement: an error saying so, nothing on stdout.
  const std::string plain = bt::paper_script("impact_pendulum_v1.scn").string();
  r = run({"contacts", plain, "--pose", "-9"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "bondsim-visual: error: " + plain +
                       ": no Contact statement, expected at least one pair (Contact NAME SIDE_A "
                       "SIDE_B;) to query\n");
}

TEST(CliContacts, Errors) {
  bt::TempDir d;
  const std::string head = "Project P Joint 1 revolute z Joint 2 revolute z;\ncube A 1 1 1;\nSet P add A;\n";
  fs::path s = d.write("unknown.scn", head + "Contact T P Q;\n");
  Outcome r = run({"contacts", s.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, s.string() + ":4:13: error: unknown name 'Q' in contact 'T', expected a body P or "
                                "P#1 .. P#2 (the system has 2 joints), or a set added to one\n");
  s = d.write("empty.scn", head + "Contact T P#2 P;\n");
  r = run({"contacts", s.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, s.string() + ":4:11: error: body 'P#2' with no geometry (no Set adds to it) in "
                                "contact 'T', expected a body with shapes or parts\n");
  bondsim::geometry::TriangleSoup open = bt::box_mesh(5, 5, 5);
  open.triangles.erase(open.triangles.begin());
  bondsim::geometry::write_binary_stl(d.path() / "Open.stl", open, "Open");
  s = d.write("open.scn", head + "Part Open;\nSet P#1 add Open;\nContact T P#1 P;\n");
  r = run({"contacts", s.string(), "--parts", d.path().string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind(s.string() + ":6:11: error: part 'Open' in contact 'T' is not a closed surface: ", 0), 0u)
      << r.err;
  EXPECT_EQ(r.out, "");
}
