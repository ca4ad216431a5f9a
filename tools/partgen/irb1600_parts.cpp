#include "tools/partgen/irb1600_parts.h"

#include <numbers>

#include "tools/partgen/solid_builder.h"

namespace bondsim::partgen {
namespace {

constexpr double pi = std::numbers::pi;
// Kinematic landmarks (Table 4 / Eq. 1 with L1 = 486.5, L2 = 150, L4 = 475, L5 = 600,
// L6 = 65 mm).
constexpr double j2_x = 150.0, j2_z = 486.5;
constexpr double j3_x = 150.0, j3_z = 961.5;
constexpr double wrist_x = 750.0, wrist_z = 961.5;
constexpr double flange_x = 815.0;

geometry::TriangleSoup named(const char* name) {
  geometry::TriangleSoup soup;
  soup.source = name;
  return soup;
}

// A profile in the x-z plane: the upper half-disc of radius r about (cx, cz) on top of
// the rectangle [cx - r, cx + r] x [bottom, cz].
Polygon tombstone(double cx, double cz, double r, double bottom, int segments) {
  Polygon p{{cx - r, bottom}, {cx + r, bottom}};
  const Polygon top = arc({cx, cz}, r, 0.0, pi, segments);
  p.insert(p.end(), top.begin(), top.end());
  return p;
}

void append_circle(std::vector<Eigen::Vector2d>& pts, double cx, double cz, double r, int n) {
  const Polygon c = regular_polygon({cx, cz}, r, n);
  pts.insert(pts.end(), c.begin(), c.end());
}

}  // namespace

geometry::TriangleSoup irb1600_body0() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-1_Body0");
  // Foot plate with chamfered corners, bolted to the floor.
  const Polygon foot{{-230.0, -240.0}, {210.0, -240.0}, {260.0, -190.0}, {260.0, 190.0},
                     {210.0, 240.0},   {-230.0, 240.0}, {-280.0, 190.0}, {-280.0, -190.0}};
  add_prism(soup, foot, plane_xy(), 0.0, 40.0);
  // Pedestal carrying the axis-1 bearing; the turret stands on its top at z = 160.
  add_cylinder(soup, Axis::Z, Eigen::Vector3d::Zero(), 200.0, 64, 40.0, 160.0);
  // Cable connection box at the rear, against the foot's back face.
  add_box(soup, {-370.0, -120.0, 0.0}, {-280.0, 120.0, 130.0});
  return soup;
}

geometry::TriangleSoup irb1600_body1() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-7_Body1");
  // Rotating drum on the pedestal.
  add_cylinder(soup, Axis::Z, Eigen::Vector3d::Zero(), 200.0, 64, 160.0, 300.0);
  // Shoulder column, rounded about the joint-2 axis, between y = -100 and 130.
  add_prism(soup, tombstone(j2_x, j2_z, 130.0, 300.0, 48), plane_xz(), -100.0, 130.0);
  // Axis-2 motor and gearbox cover on the +y side of the shoulder.
  add_cylinder(soup, Axis::Y, {j2_x, 0.0, j2_z}, 70.0, 48, 130.0, 260.0);
  // Axis-1 motor standing on the drum behind the column.
  add_cylinder(soup, Axis::Z, {-120.0, 60.0, 0.0}, 60.0, 32, 300.0, 450.0);
  return soup;
}

geometry::TriangleSoup irb1600_body2() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-4_Body2");
  // The 475 mm upper arm beside the shoulder (y in [-210, -130]): the convex hull of
  // its two bearing bosses, radius 100 at joint 2 and 80 at joint 3.
  std::vector<Eigen::Vector2d> pts;
  append_circle(pts, j2_x, j2_z, 100.0, 48);
  append_circle(pts, j3_x, j3_z, 80.0, 48);
  add_prism(soup, convex_hull(pts), plane_xz(), -210.0, -130.0);
  return soup;
}

geometry::TriangleSoup irb1600_body3() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-5_Body3");
  // Elbow housing against the arm's inner face (y = -130), round about joint 3, flat
  // at the front (x = 250) where the forearm bearing sits and at the back (x = -85)
  // where the axis-4 motor sits.
  std::vector<Eigen::Vector2d> pts;
  append_circle(pts, j3_x, j3_z, 100.0, 48);
  append_circle(pts, 0.0, j3_z, 85.0, 48);
  pts.insert(pts.end(), {{250.0, j3_z - 100.0}, {250.0, j3_z + 100.0},
                         {-85.0, j3_z - 85.0}, {-85.0, j3_z + 85.0}});
  add_prism(soup, convex_hull(pts), plane_xz(), -130.0, 110.0);
  // Forearm bearing on the joint-4 axis.
  add_cylinder(soup, Axis::X, {0.0, 0.0, j3_z}, 75.0, 48, 250.0, 320.0);
  // Axis-4 motor behind the housing.
  add_cylinder(soup, Axis::X, {0.0, 0.0, j3_z}, 55.0, 32, -175.0, -85.0);
  return soup;
}

geometry::TriangleSoup irb1600_body4() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-3_Body4");
  // Forearm tube from the elbow bearing to the wrist fork.
  add_cylinder(soup, Axis::X, {0.0, 0.0, wrist_z}, 58.0, 48, 320.0, 680.0);
  // The fork's two cheeks either side of the wrist (|y| in [30, 45]), round about the
  // joint-5 axis; their faces at x = 680 lie inside the tube's end face.
  Polygon cheek{{680.0, wrist_z - 36.0}};
  const Polygon round = arc({wrist_x, wrist_z}, 36.0, -pi / 2.0, pi / 2.0, 24);
  cheek.insert(cheek.end(), round.begin(), round.end());
  cheek.emplace_back(680.0, wrist_z + 36.0);
  add_prism(soup, cheek, plane_xz(), 30.0, 45.0);
  add_prism(soup, cheek, plane_xz(), -45.0, -30.0);
  return soup;
}

geometry::TriangleSoup irb1600_body5() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-2_Body5");
  // Wrist between the fork's cheeks (|y| <= 30): round about the joint-5 axis at the
  // back, flat at x = 790 in front, with a short nose out to the flange.
  Polygon wrist = arc({wrist_x, wrist_z}, 36.0, pi / 2.0, 1.5 * pi, 24);
  wrist.emplace_back(790.0, wrist_z - 36.0);
  wrist.emplace_back(790.0, wrist_z + 36.0);
  add_prism(soup, wrist, plane_xz(), -30.0, 30.0);
  add_cylinder(soup, Axis::X, {0.0, 0.0, wrist_z}, 28.0, 32, 790.0, 800.0);
  return soup;
}

geometry::TriangleSoup irb1600_body6() {
  auto soup = named("IRB1600_X-120_m2004_rev0_01-6_Body6");
  // Tool flange (diameter 63), its face the plane x = 815 through the probe point.
  add_cylinder(soup, Axis::X, {0.0, 0.0, wrist_z}, 31.5, 48, 800.0, flange_x);
  return soup;
}

}  // namespace bondsim::partgen
