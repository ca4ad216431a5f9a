// Mass properties of closed triangle meshes (divergence theorem, Eberly 2002) against
// closed-form solid formulas: box, regular-prism (exact) and cylinder (limit), a moved
// body (parallel-axis theorem), and a mesh that went through a binary STL file.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include <Eigen/Geometry>

#include "geometry/mass/mesh_mass_properties.h"
#include "geometry/topology/mesh_topology.h"
#include "tests/geometry/test_meshes.h"
#include "geometry/meshfile/read_mesh.h"
#include "geometry/meshfile/write_stl.h"

using bondsim::geometry::TriangleSoup;
using bondsim::geometry::inertia_about;
using bondsim::geometry::mass_properties;
using bondsim::geometry::MassProperties;
using bondsim::geometry::MeshError;
using bondsim::geometry::with_mass;
using bondsim::testing::box_mesh;
using bondsim::testing::prism_mesh;

namespace {

constexpr double pi = std::numbers::pi;

// The formulas are exact for these polyhedra; what is left is double rounding in sums
// of a few hundred terms of size ~ the result: 1e-12 relative is ~5e3 ulps of margin.
constexpr double kExact = 1e-12;

void expect_matrix_near(const Eigen::Matrix3d& got, const Eigen::Matrix3d& want, double rel) {
  const double scale = want.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(got(i, j), want(i, j), rel * scale) << "entry (" << i << ", " << j << ")";
    }
  }
}

// Regular n-gon of circumradius r: area and polar second moment of area about its
// centre, summed over its n isosceles triangles (apex at the centre, legs r, apex angle
// t = 2 pi / n): each has area r^2 sin t / 2 and polar moment (A/6)(|p|^2 + |q|^2 + p.q)
// = A r^2 (2 + cos t) / 6 about the apex.
double ngon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2 * pi / n); }
double ngon_polar(int n, double r) {
  const double t = 2 * pi / n;
  return ngon_area(n, r) * r * r * (2 + std::cos(t)) / 6;
}

TriangleSoup moved(TriangleSoup s, const Eigen::Isometry3d& T) {
  for (auto& p : s.positions) p = T * p;
  return s;
}

}  // namespace

TEST(MeshMassProperties, BoxMatchesTheSolidBoxFormulas) {
  const double a = 2.0, b = 3.0, c = 5.0, rho = 7.0;
  const MassProperties m = mass_properties(box_mesh(a, b, c), rho);
  const double mass = rho * a * b * c;
  EXPECT_NEAR(m.volume, a * b * c, kExact * a * b * c);
  EXPECT_NEAR(m.mass, mass, kExact * mass);
  EXPECT_TRUE(m.com.isApprox(Eigen::Vector3d(a / 2, b / 2, c / 2), kExact));
  const Eigen::Matrix3d want =
      Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal() * (mass / 12);
  expect_matrix_near(m.inertia_com, want, kExact);
  // About the corner at the origin: the textbook (m/3)(b^2 + c^2) and -(m/4) a b.
  Eigen::Matrix3d corner;
  corner << (b * b + c * c) / 3, -a * b / 4, -a * c / 4,  //
      -a * b / 4, (a * a + c * c) / 3, -b * c / 4,         //
      -a * c / 4, -b * c / 4, (a * a + b * b) / 3;
  expect_matrix_near(m.inertia_origin, mass * corner, kExact);
}

TEST(MeshMassProperties, RegularPrismMatchesTheExactPrismFormulas) {
  const double r = 0.3, h = 1.7, rho = 2700.0;
  for (int n : {3, 5, 8, 16, 33}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const MassProperties m = mass_properties(prism_mesh(n, r, h), rho);
    const double mass = rho * ngon_area(n, r) * h;
    EXPECT_NEAR(m.mass, mass, kExact * mass);
    EXPECT_NEAR(m.com.norm() - h / 2, 0.0, kExact * h);
    EXPECT_NEAR(m.com.z(), h / 2, kExact * h);
    // A regular polygon's second moment is isotropic in its plane (n >= 3): each
    // in-plane axis carries half the polar moment.
    const double axial = rho * h * ngon_polar(n, r);
    const double transverse = axial / 2 + mass * h * h / 12;
    expect_matrix_near(m.inertia_com, Eigen::Vector3d(transverse, transverse, axial).asDiagonal(),
                       kExact);
  }
}

TEST(MeshMassProperties, PrismsConvergeToTheCylinderAtSecondOrder) {
  const double r = 0.5, h = 2.0;
  const double volume = pi * r * r * h;
  const double axial = volume * r * r / 2;                          // unit density
  const double transverse = volume * (3 * r * r + h * h) / 12;
  double previous_volume_error = 0.0;
  for (int n = 8; n <= 256; n *= 2) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const MassProperties m = mass_properties(prism_mesh(n, r, h), 1.0);
    const double t = 2 * pi / n;
    // Inscribed n-gon: A_n / (pi r^2) = sin(t) / t, and 1 - sin(t)/t <= t^2 / 6.
    const double volume_error = 1 - m.volume / volume;
    EXPECT_GT(volume_error, 0.0);
    EXPECT_LE(volume_error, t * t / 6);
    // J_n / J = (sin t / t)(2 + cos t) / 3, each factor short of 1 by at most t^2 / 6.
    EXPECT_GT(1 - m.inertia_com(2, 2) / axial, 0.0);
    EXPECT_LE(1 - m.inertia_com(2, 2) / axial, t * t / 3);
    EXPECT_LE(std::abs(1 - m.inertia_com(0, 0) / transverse), t * t / 3);
    if (previous_volume_error > 0) {
      // Halving t quarters the error: 1 - sin t / t = t^2/6 - t^4/120 + ..., so the
      // ratio is 4 (1 - 3 T^2 / 80 + ...) with T the coarser step: 3.907 at n = 8.
      EXPECT_GT(previous_volume_error / volume_error, 3.85);
      EXPECT_LT(previous_volume_error / volume_error, 4.0 + 1e-9);
    }
    previous_volume_error = volume_error;
  }
}

TEST(MeshMassProperties, MovedBodyObeysTheParallelAxisTheorem) {
  const double rho = 1.5;
  const TriangleSoup local = box_mesh(0.4, 1.1, 2.3);
  const MassProperties at_origin = mass_properties(local, rho);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  T.pretranslate(Eigen::Vector3d(850.0, -120.0, 961.5));  // as far out as the robot's parts
  const MassProperties m = mass_properties(moved(local, T), rho);
  const Eigen::Matrix3d R = T.linear();
  EXPECT_NEAR(m.mass, at_origin.mass, kExact * at_origin.mass);
  EXPECT_TRUE(m.com.isApprox(T * at_origin.com, kExact));
  // Rotated inertia about the centre, then the parallel-axis theorem for the origin:
  // the corners sit ~1000 from the origin, 1e-12 relative to that is ~1e-9 absolute on
  // a body of size ~1, so compare the centred tensor at 1e-9 relative to its size.
  const Eigen::Matrix3d centred = R * at_origin.inertia_com * R.transpose();
  expect_matrix_near(m.inertia_com, centred, 1e-9);
  const Eigen::Vector3d c = m.com;
  const Eigen::Matrix3d shifted =
      centred + m.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  expect_matrix_near(m.inertia_origin, shifted, kExact);
  expect_matrix_near(inertia_about(m, Eigen::Vector3d::Zero()), m.inertia_origin, kExact);
  expect_matrix_near(inertia_about(m, m.com), m.inertia_com, kExact);
}

TEST(MeshMassProperties, TwoSeparateSolidsAddUp) {
  TriangleSoup s = box_mesh(1, 1, 1);
  const TriangleSoup other = moved(prism_mesh(12, 0.5, 2.0),
                                   Eigen::Isometry3d(Eigen::Translation3d(4, 0, 0)));
  const MassProperties a = mass_properties(s, 1.0), b = mass_properties(other, 1.0);
  const auto base = static_cast<std::uint32_t>(s.positions.size());
  s.positions.insert(s.positions.end(), other.positions.begin(), other.positions.end());
  for (auto t : other.triangles) s.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const MassProperties both = mass_properties(s, 1.0);
  EXPECT_NEAR(both.volume, a.volume + b.volume, kExact * both.volume);
  EXPECT_TRUE(both.com.isApprox((a.mass * a.com + b.mass * b.com) / (a.mass + b.mass), kExact));
  expect_matrix_near(both.inertia_origin, a.inertia_origin + b.inertia_origin, kExact);
}

TEST(MeshMassProperties, MeshReadBackFromStlKeepsItsProperties) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("bondsim_mass_" + std::to_string(::getpid()) + ".stl");
  const TriangleSoup prism = moved(prism_mesh(24, 31.5, 15.0),
                                   Eigen::Isometry3d(Eigen::Translation3d(800, 0, 961.5)));
  bondsim::geometry::write_binary_stl(file, prism, "prism");
  const TriangleSoup back = bondsim::geometry::read_mesh(file);
  std::filesystem::remove(file);
  const MassProperties want = mass_properties(prism, 1.0), got = mass_properties(back, 1.0);
  // STL rounds every coordinate to float (relative 6e-8 of ~1000 = 6e-5 absolute); on a
  // body of size ~30 that moves the volume (cubic in size) by ~3 * 6e-5 / 15 ~ 1e-5
  // relative, the inertia (quintic) by ~2e-5: 1e-4 bounds both.
  EXPECT_NEAR(got.volume, want.volume, 1e-4 * want.volume);
  EXPECT_LT((got.com - want.com).norm(), 1e-4);
  expect_matrix_near(got.inertia_com, want.inertia_com, 1e-4);
}

TEST(MeshMassProperties, WithMassRescalesInertiaOnly) {
  const MassProperties m = mass_properties(box_mesh(1, 2, 3), 1.0);
  const MassProperties k = with_mass(m, 12.0);
  EXPECT_DOUBLE_EQ(k.mass, 12.0);
  EXPECT_DOUBLE_EQ(k.volume, m.volume);
  EXPECT_TRUE(k.com.isApprox(m.com));
  expect_matrix_near(k.inertia_com, m.inertia_com * 2.0, kExact);
  EXPECT_THROW((void)with_mass(m, -1.0), std::invalid_argument);
}

TEST(MeshMassProperties, InwardMeshIsRejected) {
  TriangleSoup s = box_mesh(1, 1, 1);
  for (auto& t : s.triangles) std::swap(t[1], t[2]);
  try {
    (void)mass_properties(s, 1.0);
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("faces inward"), std::string::npos) << e.what();
  }
}

TEST(MeshMassProperties, OpenMeshIsRejected) {
  TriangleSoup s = prism_mesh(6, 1.0, 1.0);
  s.triangles.erase(s.triangles.begin() + 2);
  EXPECT_THROW((void)mass_properties(s, 1.0), MeshError);
}

TEST(MeshMassProperties, BadDensityIsRejected) {
  EXPECT_THROW((void)mass_properties(box_mesh(1, 1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW((void)mass_properties(box_mesh(1, 1, 1), std::nan("")), std::invalid_argument);
}
