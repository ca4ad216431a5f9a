#include "geometry/mass/mesh_mass_properties.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/topology/mesh_topology.h"

namespace bondsim::geometry {
namespace {

// The polynomial subexpressions of Eberly's algorithm for one coordinate of the three
// corners: f1 = sum w, f2 = sum of degree-2 monomials, f3 = degree 3, g_i = f2 + w_i
// (f1 + w_i).
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};

Sub subexpressions(double w0, double w1, double w2) {
  const double t0 = w0 + w1;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  Sub s{};
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

// Integrals over the solid of {1, x, y, z, x^2, y^2, z^2, xy, yz, zx} (unit density).
using Integrals = std::array<double, 10>;

void accumulate(Integrals& in, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                const Eigen::Vector3d& p2) {
  const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);  // twice the area times the normal
  const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
  const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
  const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
  in[0] += d.x() * x.f1;
  in[1] += d.x() * x.f2;
  in[2] += d.y() * y.f2;
  in[3] += d.z() * z.f2;
  in[4] += d.x() * x.f3;
  in[5] += d.y() * y.f3;
  in[6] += d.z() * z.f3;
  in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
  in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
  in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
}

void scale(Integrals& in) {
  constexpr std::array<double, 10> k{1.0 / 6,  1.0 / 24, 1.0 / 24, 1.0 / 24,  1.0 / 60,
                                     1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (std::size_t i = 0; i < in.size(); ++i) in[i] *= k[i];
}

Eigen::Matrix3d skew_square(const Eigen::Vector3d& r) {
  // |r|^2 E - r r^T: the inertia of a unit point mass at r about the origin.
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

}  // namespace

MassProperties mass_properties(const geometry::TriangleSoup& soup, double density) {
  if (!std::isfinite(density) || density <= 0.0) {
    std::ostringstream s;
    s << soup.source << ": error: density " << density << ", expected a finite value > 0";
    throw std::invalid_argument(s.str());
  }
  const std::vector<Shell> shells = closed_shells(soup);

  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const auto& p : soup.positions) ref += p;
  ref /= static_cast<double>(soup.positions.size());

  Integrals total{};
  for (std::size_t s = 0; s < shells.size(); ++s) {
    Integrals in{};
    for (const std::size_t t : shells[s].triangles) {
      const auto& tri = soup.triangles[t];
      accumulate(in, soup.positions[tri[0]] - ref, soup.positions[tri[1]] - ref,
                 soup.positions[tri[2]] - ref);
    }
    scale(in);
    if (!(in[0] > 0.0)) {
      std::ostringstream m;
      m.precision(9);
      m << "shell " << s + 1 << " of " << shells.size() << " (" << shells[s].triangles.size()
        << " triangles) encloses the volume " << in[0]
        << ": it faces inward (or is a cavity, which is not supported), expected outward-facing"
           " triangles (counter-clockwise seen from outside)";
      throw MeshError(soup.source, m.str());
    }
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += in[i];
  }

  MassProperties out;
  out.volume = total[0];
  out.mass = density * total[0];
  const Eigen::Vector3d c(total[1] / total[0], total[2] / total[0], total[3] / total[0]);
  // Second moments about the centroid of the corners, then moved to the centre of mass.
  Eigen::Matrix3d about_ref;
  about_ref(0, 0) = total[5] + total[6];
  about_ref(1, 1) = total[4] + total[6];
  about_ref(2, 2) = total[4] + total[5];
  about_ref(0, 1) = about_ref(1, 0) = -total[7];
  about_ref(1, 2) = about_ref(2, 1) = -total[8];
  about_ref(0, 2) = about_ref(2, 0) = -total[9];
  about_ref *= density;
  out.com = ref + c;
  out.inertia_com = about_ref - out.mass * skew_square(c);
  out.inertia_origin = out.inertia_com + out.mass * skew_square(out.com);
  return out;
}

MassProperties with_mass(const MassProperties& props, double mass) {
  if (!std::isfinite(mass) || mass <= 0.0 || !(props.mass > 0.0)) {
    throw std::invalid_argument("with_mass: mass " + std::to_string(mass) +
                                ", expected a finite value > 0 for a solid of positive mass");
  }
  MassProperties out = props;
  const double k = mass / props.mass;
  out.mass = mass;
  out.inertia_com *= k;
  out.inertia_origin *= k;
  return out;
}

Eigen::Matrix3d inertia_about(const MassProperties& props, const Eigen::Vector3d& point) {
  return props.inertia_com + props.mass * skew_square(props.com - point);
}

}  // namespace bondsim::geometry
