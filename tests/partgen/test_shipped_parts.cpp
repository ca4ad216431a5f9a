// The shipped parts (models/parts/*.stl): reproducible from bondsim-partgen to the
// byte, closed and outward, free of overlap, and in the right place for the paper's
// scene scripts (Tables 2 and 4).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <unistd.h>

#include "geometry/mass/mesh_mass_properties.h"
#include "geometry/topology/mesh_topology.h"
#include "tests/partgen/ray_winding.h"
#include "geometry/meshfile/read_mesh.h"

namespace fs = std::filesystem;
using bondsim::geometry::read_mesh;
using bondsim::geometry::TriangleSoup;
using bondsim::geometry::closed_shells;
using bondsim::geometry::mass_properties;
using bondsim::testing::cast_rays;
using bondsim::testing::winding_at;

namespace {

constexpr double pi = std::numbers::pi;
const fs::path kParts = BONDSIM_PARTS_DIR;
const std::string kIrb = "IRB1600_X-120_m2004_rev0_01-";
// The seven bodies of Table 4, in body order 0..6.
const std::vector<std::string> kIrbBodies = {kIrb + "1_Body0", kIrb + "7_Body1", kIrb + "4_Body2",
                                             kIrb + "5_Body3", kIrb + "3_Body4", kIrb + "2_Body5",
                                             kIrb + "6_Body6"};
const std::vector<std::string> kAllParts = [] {
  std::vector<std::string> all{"Base", "Ground", "Pendulum"};
  all.insert(all.end(), kIrbBodies.begin(), kIrbBodies.end());
  return all;
}();

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TriangleSoup part(const std::string& name) { return read_mesh(kParts / (name + ".stl")); }

struct Box {
  Eigen::Vector3d lo, hi;
};
Box bounds(const TriangleSoup& s) {
  Box b{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300)};
  for (const auto& p : s.positions) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

// Total area of the triangles lying in the plane coord[axis] == value with their
// outward normal along `sign` * axis, and whether one of them contains `point`.
struct Face {
  double area = 0.0;
  bool contains = false;
};
Face face_in_plane(const TriangleSoup& s, int axis, double value, double sign,
                   const Eigen::Vector3d& point) {
  Face f;
  for (const auto& t : s.triangles) {
    const auto &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
    if (a[axis] != value || b[axis] != value || c[axis] != value) continue;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n[axis] * sign <= 0) continue;
    f.area += 0.5 * n.norm();
    const double ab = (b - a).cross(point - a)[axis] * sign, bc = (c - b).cross(point - b)[axis] * sign,
                 ca = (a - c).cross(point - c)[axis] * sign;
    if (ab >= 0 && bc >= 0 && ca >= 0) f.contains = true;
  }
  return f;
}

}  // namespace

TEST(ShippedParts, GeneratorReproducesTheCommittedFilesByteForByte) {
  const fs::path out = fs::temp_directory_path() / ("bondsim_partgen_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(BONDSIM_PARTGEN_EXE) + " '" + out.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::set<std::string> generated, committed;
  for (const auto& e : fs::directory_iterator(out)) generated.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(kParts)) {
    if (e.path().extension() == ".stl") committed.insert(e.path().filename().string());
  }
  EXPECT_EQ(generated, committed) << "regenerate with: bondsim-partgen models/parts";
  for (const auto& name : kAllParts) {
    EXPECT_TRUE(generated.contains(name + ".stl")) << name;
    EXPECT_EQ(bytes_of(out / (name + ".stl")), bytes_of(kParts / (name + ".stl")))
        << name << ".stl differs from the generator's output; regenerate with: "
        << "bondsim-partgen models/parts";
  }
  fs::remove_all(out);
}

// One test per part, so that ctest runs them side by side (the ray census is the
// suite's slowest check: ~1 s per part under the sanitizers).
class EveryPart : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPart, IsClosedOutwardAndFreeOfOverlap) {
  const TriangleSoup s = part(GetParam());
  ASSERT_NO_THROW((void)closed_shells(s));
  const double volume = mass_properties(s, 1.0).volume;  // throws if a shell faces inward
  for (int axis = 0; axis < 3; ++axis) {
    SCOPED_TRACE("rays along axis " + std::to_string(axis));
    const auto census = cast_rays(s, axis, 256);
    EXPECT_TRUE(census.ends_outside);
    // Solids only touch: a stretch inside two of them can only be float rounding of a
    // shared face (coordinates ~1000 in single precision: ~6e-5), never real overlap.
    EXPECT_LT(census.longest_overlap, 1e-3);
    EXPECT_LT(census.longest_negative, 1e-3);
    // The midpoint rule errs only in the cells a projected edge cuts, so its error is
    // first order in the cell size: measured on these parts it is at most 0.9% at 256
    // cells (the Base, whose 4.16 mm plates are the thinnest feature against its
    // extent) and about 4 times that at 64.  2% is that worst case with a factor 2 to
    // spare; an overlap would add its whole volume (and trip the check above).
    EXPECT_NEAR(census.inside_volume, volume, 0.02 * volume);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedParts, EveryPart, ::testing::ValuesIn(kAllParts),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string id = param.param;
                           for (char& c : id) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return id;
                         });

TEST(ShippedParts, GroundSurfaceIsThePlaneOfTable2) {
  // Table 2 places Ground at (shift x 173.648): its surface must be the part's x = 0
  // plane, facing -x (up, the model's x points down), the solid at x > 0.
  const TriangleSoup g = part("Ground");
  const Box b = bounds(g);
  EXPECT_EQ(b.lo.x(), 0.0);
  EXPECT_EQ(b.lo.x() + 173.648, 173.648);
  const Face top = face_in_plane(g, 0, 0.0, -1.0, {0.0, 0.0, 1.0});
  EXPECT_NEAR(top.area, 1500.0 * 500.0, 1e-6 * 1500.0 * 500.0);  // Table 1's 1500 x 500
  EXPECT_EQ(b.lo, Eigen::Vector3d(0, -500, 0));
  EXPECT_EQ(b.hi, Eigen::Vector3d(50, 1000, 500));
}

TEST(ShippedParts, PendulumHasItsTipAtY1000AndTheRodOfTheDynamics) {
  const TriangleSoup p = part("Pendulum");
  const Box b = bounds(p);
  EXPECT_EQ(b.hi.y(), 1000.0);
  // The probe (shift y 1000) is on the tip face.
  const Face tip = face_in_plane(p, 1, 1000.0, +1.0, {0.0, 1000.0, 0.0});
  EXPECT_TRUE(tip.contains);
  // The rod's diameter is D = 21.84 mm: corners on the circle of radius 10.92, its
  // 32-gon cross-section area 0.5 * 32 r^2 sin(2 pi / 32).
  const double r = 21.84 / 2;
  for (const auto& q : p.positions) {
    if (q.y() > 100) {
      EXPECT_NEAR(std::hypot(q.x(), q.z()), r, 1e-5);
    }
  }
  const double rod_area = 0.5 * 32 * r * r * std::sin(2 * pi / 32);
  EXPECT_NEAR(tip.area, rod_area, 1e-4 * rod_area);
  // The pin is on the z axis at the origin: inside at both ends, outside beyond them.
  EXPECT_EQ(winding_at(p, {0.0, 0.0, 18.0}), 1);
  EXPECT_EQ(winding_at(p, {0.0, 0.0, -18.0}), 1);
  EXPECT_EQ(winding_at(p, {0.0, 0.0, 19.5}), 0);
  EXPECT_EQ(b.lo.z(), -19.0);
  EXPECT_EQ(b.hi.z(), 19.0);
  // The hub (radius 12) surrounds the pin; the rod runs along +y only.
  EXPECT_NEAR(b.lo.y(), -12.0, 1e-5);
  EXPECT_EQ(winding_at(p, {0.0, 500.0, 0.0}), 1);
  EXPECT_EQ(winding_at(p, {0.0, -500.0, 0.0}), 0);
}

TEST(ShippedParts, BaseAfterTable2PlacementIsTable1Base) {
  // Table 2: Base (shift x 12 y -10 euler 0 -90 0) maps a part point p to the model
  // point m = (12, -10, 0) + Ry(-90) p = (12 - p_z, p_y - 10, p_x).
  const Eigen::Matrix3d R{{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};  // Ry(-90 deg)
  ASSERT_EQ(R.determinant(), 1.0);  // a rotation: the winding still means outside
  TriangleSoup m = part("Base");
  for (auto& p : m.positions) p = Eigen::Vector3d(12.0, -10.0, 0.0) + R * p;
  const Box b = bounds(m);
  // Table 1's base: plates x[-28, 12], y[-10, 10], |z| in [10.84, 15]; bridge x[-28, -23];
  // post (diameter 5) from x = -28 up to -48.
  EXPECT_NEAR(b.lo.x(), -48.0, 1e-5);
  EXPECT_NEAR(b.hi.x(), 12.0, 1e-5);
  EXPECT_NEAR(b.lo.y(), -10.0, 1e-5);
  EXPECT_NEAR(b.hi.y(), 10.0, 1e-5);
  EXPECT_NEAR(b.lo.z(), -15.0, 1e-5);
  EXPECT_NEAR(b.hi.z(), 15.0, 1e-5);
  // Volume: Table 1's three cubes plus its 16-sided cylinder (resolution 16).
  const double table1 = 2 * 40 * 20 * 4.16 + 5 * 20 * 21.68 + 0.5 * 16 * 2.5 * 2.5 * std::sin(2 * pi / 16) * 20;
  EXPECT_NEAR(mass_properties(m, 1.0).volume, table1, 1e-5 * table1);
  // Inside each of Table 1's solids, and not between the plates where the hub swings.
  EXPECT_EQ(winding_at(m, {0.0, 0.0, 13.0}), 1);    // plate T0000170
  EXPECT_EQ(winding_at(m, {0.0, 0.0, -13.0}), 1);   // plate T0000171
  EXPECT_EQ(winding_at(m, {-25.0, 0.0, 0.0}), 1);   // bridge T0000172
  EXPECT_EQ(winding_at(m, {-40.0, 0.0, 0.0}), 1);   // post T0000173
  EXPECT_EQ(winding_at(m, {0.0, 0.0, 0.0}), 0);     // the pin's place
  EXPECT_EQ(winding_at(m, {-40.0, 0.0, 2.4}), 1);   // within the post's radius 2.5
  EXPECT_EQ(winding_at(m, {-40.0, 0.0, 2.6}), 0);
}

TEST(ShippedParts, IrbFlangeFaceHoldsTheProbePoint) {
  // Table 4's probe: (shift x 65) of body 6's frame at (750, 0, 961.5).
  const TriangleSoup f = part(kIrbBodies[6]);
  const Box b = bounds(f);
  EXPECT_EQ(b.hi.x(), 815.0);
  const Face face = face_in_plane(f, 0, 815.0, +1.0, {815.0, 0.0, 961.5});
  EXPECT_TRUE(face.contains);
  EXPECT_GT(face.area, 0.0);
}

TEST(ShippedParts, IrbBodiesSitOnTheirJoints) {
  // Each body holds its joint's axis, at the zero pose in world coordinates.
  const auto body = [](int k) { return part(kIrbBodies[static_cast<std::size_t>(k)]); };
  const TriangleSoup b0 = body(0), b1 = body(1), b2 = body(2), b3 = body(3), b4 = body(4),
                     b5 = body(5), b6 = body(6);
  EXPECT_EQ(bounds(b0).lo.z(), 0.0);                         // on the floor
  EXPECT_LT(bounds(b0).hi.z(), 200.0);
  EXPECT_EQ(winding_at(b1, {0.0, 0.0, 250.0}), 1);           // joint 1 axis through the turret
  EXPECT_EQ(winding_at(b1, {150.0, 0.0, 486.5}), 1);         // the shoulder, joint 2
  EXPECT_EQ(winding_at(b2, {150.0, -170.0, 486.5}), 1);      // upper arm at joint 2 ...
  EXPECT_EQ(winding_at(b2, {150.0, -170.0, 961.5}), 1);      // ... and at joint 3, 475 above
  EXPECT_EQ(winding_at(b3, {150.0, 0.0, 961.5}), 1);         // elbow on joint 3
  EXPECT_EQ(winding_at(b4, {500.0, 0.0, 961.5}), 1);         // forearm on the joint-4 axis
  EXPECT_EQ(winding_at(b5, {750.0, 0.0, 961.5}), 1);         // wrist centre, joint 5
  EXPECT_EQ(winding_at(b6, {807.0, 0.0, 961.5}), 1);         // flange on the joint-6 axis
  // Sensible envelopes (the real robot's are similar: see docs/parts.md).
  const auto within = [](const TriangleSoup& s, Eigen::Vector3d lo, Eigen::Vector3d hi) {
    const Box b = bounds(s);
    return (b.lo.array() >= lo.array()).all() && (b.hi.array() <= hi.array()).all();
  };
  EXPECT_TRUE(within(b0, {-400, -300, 0}, {300, 300, 200}));
  EXPECT_TRUE(within(b1, {-300, -300, 150}, {300, 300, 650}));
  EXPECT_TRUE(within(b2, {0, -260, 350}, {300, -100, 1100}));
  EXPECT_TRUE(within(b3, {-200, -150, 800}, {330, 150, 1100}));
  EXPECT_TRUE(within(b4, {300, -80, 880}, {800, 80, 1040}));
  EXPECT_TRUE(within(b5, {700, -40, 900}, {805, 40, 1020}));
  EXPECT_TRUE(within(b6, {790, -40, 920}, {815, 40, 1000}));
}

TEST(ShippedParts, IrbMassByVolumeIsCarriedByBaseAndTurret) {
  // The dynamics spreads 250 kg over the bodies in proportion to volume (paper 5.2).
  std::vector<double> volume;
  double total = 0.0;
  for (const auto& name : kIrbBodies) {
    volume.push_back(mass_properties(part(name), 1.0).volume);
    total += volume.back();
  }
  for (std::size_t k = 0; k < volume.size(); ++k) {
    std::printf("body %zu  %-40s %9.2f cm^3  %7.2f kg\n", k, kIrbBodies[k].c_str(),
                volume[k] / 1000.0, 250.0 * volume[k] / total);
  }
  for (std::size_t k = 2; k < volume.size(); ++k) {
    EXPECT_GT(volume[0], volume[k]);
    EXPECT_GT(volume[1], volume[k]);
  }
  EXPECT_GT(volume[0] + volume[1], 0.5 * total);
  // Outward along the arm each body is lighter than the one it rides on, from 3 on.
  for (std::size_t k = 4; k < volume.size(); ++k) EXPECT_LT(volume[k], volume[k - 1]);
}

TEST(ShippedParts, IrbBodiesDoNotOverlapAtTheZeroPose) {
  TriangleSoup all;
  for (const auto& name : kIrbBodies) {
    const TriangleSoup s = part(name);
    const auto base = static_cast<std::uint32_t>(all.positions.size());
    all.positions.insert(all.positions.end(), s.positions.begin(), s.positions.end());
    for (auto t : s.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_LT(cast_rays(all, axis, 256).longest_overlap, 1e-3) << "axis " << axis;
  }
}
