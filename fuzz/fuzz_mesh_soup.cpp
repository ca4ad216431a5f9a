// Mesh topology and mass properties on arbitrary triangle soups (geometry/topology,
// geometry/mass).  The input is read as a binary STL body (after the 80-byte header
// and the count, which seeds from models/parts/*.stl carry): 50-byte records of a
// normal and three corners (f32 x, y, z).  Corners equal bit for bit share a vertex,
// as the mesh reader welds them, so mutations of a closed part stay mostly closed and
// reach the mass integrals.
//
// Checked beyond "no crash": a soup that is refused raises MeshError (a message); one
// that is accepted has finite, positive volume and mass, a finite centre, and a
// symmetric inertia tensor with non-negative principal moments that satisfy the
// triangle inequality (to a relative 1e-6: rounding of the closed-form sums, which
// cancel for thin or far-off shapes).

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <array>
#include <string>

#include "geometry/mass/mesh_mass_properties.h"
#include "geometry/topology/mesh_topology.h"

namespace {

constexpr std::size_t kMaxTriangles = 400;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_mesh_soup: %s\n", what.c_str());
  std::abort();
}

float f32_at(const std::uint8_t* p) {
  float f;
  std::memcpy(&f, p, 4);
  return f;
}

// Welds corners equal bit for bit into one vertex, numbered in order of first use (as
// the mesh reader does).  This is the harness's own set-up, not code under test, so it is
// left out of the coverage instrumentation and uses an open-addressing table instead of a
// std::map: the map's instrumented tree walks took 40% of an execution and their branch
// counts fed the fuzzer features of no interest.
constexpr std::size_t kTableSize = 4096;  // a power of two, over twice the 3 * kMaxTriangles corners
static_assert(kTableSize >= 2 * 3 * kMaxTriangles && (kTableSize & (kTableSize - 1)) == 0);

struct WeldSlot {
  std::uint32_t bits[3];
  std::uint32_t vertex;
  std::uint32_t generation;  // the slot is in use for the input of this number only
};

__attribute__((no_sanitize("coverage"))) bondsim::geometry::TriangleSoup soup_of(const std::uint8_t* data,
                                                                                 std::size_t size) {
  static std::array<WeldSlot, kTableSize> table{};
  static std::uint32_t generation = 0;
  if (++generation == 0) {  // wrapped: every slot's stamp could match again
    table.fill({});
    generation = 1;
  }
  bondsim::geometry::TriangleSoup soup;
  soup.source = "fuzz.stl";
  const std::size_t body = size >= 84 ? 84 : 0;
  for (std::size_t at = body; at + 50 <= size; at += 50) {
    std::array<std::uint32_t, 3> tri{};
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint8_t* p = data + at + 12 + 12 * c;
      std::uint32_t bits[3];
      std::memcpy(bits, p, 12);
      std::uint32_t h = bits[0] * 0x9E3779B1u ^ bits[1] * 0x85EBCA77u ^ bits[2] * 0xC2B2AE3Du;
      h ^= h >> 15;
      std::size_t slot = h & (kTableSize - 1);
      while (table[slot].generation == generation &&
             (table[slot].bits[0] != bits[0] || table[slot].bits[1] != bits[1] || table[slot].bits[2] != bits[2]))
        slot = (slot + 1) & (kTableSize - 1);
      if (table[slot].generation != generation) {
        table[slot] = {{bits[0], bits[1], bits[2]}, static_cast<std::uint32_t>(soup.positions.size()), generation};
        soup.positions.emplace_back(f32_at(p), f32_at(p + 4), f32_at(p + 8));
      }
      tri[c] = table[slot].vertex;
    }
    soup.triangles.push_back(tri);
  }
  return soup;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // At most kMaxTriangles records are read (a longer input is cut there): the big
  // parts among the seeds would otherwise make each execution a hundred times slower.
  const bondsim::geometry::TriangleSoup soup = soup_of(data, std::min(size, std::size_t{84 + 50 * kMaxTriangles}));
  try {
    const auto shells = bondsim::geometry::closed_shells(soup);
    std::size_t covered = 0;
    for (const auto& s : shells) covered += s.triangles.size();
    if (covered != soup.triangles.size()) fail("the shells do not cover every triangle once");
  } catch (const bondsim::geometry::MeshError& e) {
    if (e.what()[0] == '\0') fail("a MeshError without a message");
  }
  bondsim::geometry::MassProperties m;
  try {
    m = bondsim::geometry::mass_properties(soup, 1e-6);
  } catch (const bondsim::geometry::MeshError&) {
    return 0;
  }
  if (!(std::isfinite(m.volume) && m.volume > 0.0 && std::isfinite(m.mass) && m.mass > 0.0))
    fail("an accepted solid with volume " + std::to_string(m.volume) + ", mass " + std::to_string(m.mass));
  if (!m.com.allFinite() || !m.inertia_com.allFinite()) fail("an accepted solid with a non-finite centre or inertia");
  const Eigen::Matrix3d& I = m.inertia_com;
  const double scale = I.cwiseAbs().maxCoeff();
  if (scale == 0.0) return 0;
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) fail("an inertia tensor that is not symmetric");
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-6 * scale;
  if (p.minCoeff() < -tol || p[0] + p[1] < p[2] - tol) fail("principal moments of no solid body");
  return 0;
}
