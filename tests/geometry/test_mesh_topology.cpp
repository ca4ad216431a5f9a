// The closedness and orientation check that guards the divergence theorem: every edge
// shared by exactly two triangles running along it in opposite directions.

#include <gtest/gtest.h>

#include <string>

#include "geometry/topology/mesh_topology.h"
#include "tests/geometry/test_meshes.h"

using bondsim::geometry::closed_shells;
using bondsim::geometry::MeshError;
using bondsim::testing::box_mesh;
using bondsim::testing::prism_mesh;

namespace {

std::string error_of(const bondsim::geometry::TriangleSoup& s) {
  try {
    (void)closed_shells(s);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeshTopology, ClosedBoxAndPrismAreOneShell) {
  EXPECT_EQ(closed_shells(box_mesh(1, 2, 3)).size(), 1u);
  const auto shells = closed_shells(prism_mesh(7, 1.0, 2.0));
  ASSERT_EQ(shells.size(), 1u);
  EXPECT_EQ(shells[0].triangles.size(), 28u);
}

TEST(MeshTopology, TwoSeparateSolidsAreTwoShells) {
  auto s = box_mesh(1, 1, 1);
  const auto other = prism_mesh(5, 1.0, 1.0);
  const auto base = static_cast<std::uint32_t>(s.positions.size());
  for (const auto& p : other.positions) s.positions.push_back(p + Eigen::Vector3d(5, 0, 0));
  for (auto t : other.triangles) s.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const auto shells = closed_shells(s);
  ASSERT_EQ(shells.size(), 2u);
  EXPECT_EQ(shells[0].triangles.size(), 12u);
  EXPECT_EQ(shells[1].triangles.size(), 20u);
}

TEST(MeshTopology, MissingTriangleIsAnOpenMesh) {
  auto s = box_mesh(1, 1, 1);
  s.triangles.pop_back();
  const std::string e = error_of(s);
  EXPECT_EQ(e.rfind("box: error: open mesh: the edge from (", 0), 0u) << e;
  EXPECT_NE(e.find("expected every edge shared by exactly two triangles"), std::string::npos) << e;
}

TEST(MeshTopology, FlippedTriangleIsInconsistent) {
  auto s = box_mesh(1, 1, 1);
  std::swap(s.triangles[4][1], s.triangles[4][2]);
  const std::string e = error_of(s);
  EXPECT_NE(e.find("inconsistently oriented mesh"), std::string::npos) << e;
  EXPECT_NE(e.find("expected opposite directions"), std::string::npos) << e;
}

TEST(MeshTopology, EdgeOfThreeTrianglesIsNonManifold) {
  auto s = box_mesh(1, 1, 1);
  s.triangles.push_back({0, 1, 6});  // a fin through the box's diagonal
  s.triangles.push_back({1, 0, 6});
  const std::string e = error_of(s);
  EXPECT_NE(e.find("non-manifold mesh"), std::string::npos) << e;
}

TEST(MeshTopology, RepeatedCornerIsDegenerate) {
  auto s = box_mesh(1, 1, 1);
  s.triangles[0] = {0, 0, 1};
  EXPECT_NE(error_of(s).find("twice, expected three distinct corners"), std::string::npos);
}

TEST(MeshTopology, IndexBeyondPositionsIsReported) {
  auto s = box_mesh(1, 1, 1);
  s.triangles[2][2] = 40;
  EXPECT_NE(error_of(s).find("expected valid indices"), std::string::npos);
}

TEST(MeshTopology, EmptySoupIsReported) {
  bondsim::geometry::TriangleSoup s;
  s.source = "nothing.stl";
  EXPECT_EQ(error_of(s), "nothing.stl: error: no triangles, expected a closed surface");
}
