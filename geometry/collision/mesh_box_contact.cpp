#include "geometry/collision/mesh_box_contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace bondsim::geometry {

namespace {

using Eigen::Vector3d;

// The least overlap of a triangle (vertices in the box's frame) and the centred box of
// half extents `half`, over the separating axes; false when some axis separates them.
bool triangle_in_box(const std::array<Vector3d, 3>& v, const Vector3d& half, bool triangle_is_a,
                     ContactPoint& out) {
  const std::array<Vector3d, 3> edge{v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  std::array<Vector3d, 13> axes;
  std::array<bool, 13> face_of_a;  // the axis is a face normal of side A
  std::size_t count = 0;
  for (int i = 0; i < 3; ++i) {
    axes[count] = Vector3d::Unit(i);
    face_of_a[count++] = !triangle_is_a;
  }
  const Vector3d normal = edge[0].cross(edge[1]);
  const double scale = edge[0].norm() * edge[1].norm();
  if (normal.norm() > 1e-12 * scale) {
    axes[count] = normal.normalized();
    face_of_a[count++] = triangle_is_a;
  }
  for (int i = 0; i < 3; ++i)
    for (const auto& e : edge) {
      const Vector3d n = Vector3d::Unit(i).cross(e);
      const double len = n.norm();
      // Parallel edges give no axis (a face normal covers them).
      if (len > 1e-9 * e.norm()) {
        axes[count] = n / len;
        face_of_a[count++] = false;
      }
    }
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < count; ++k) {
    const Vector3d& n = axes[k];
    const double p0 = n.dot(v[0]), p1 = n.dot(v[1]), p2 = n.dot(v[2]);
    const double box = half.x() * std::abs(n.x()) + half.y() * std::abs(n.y()) + half.z() * std::abs(n.z());
    const double hi = std::max({p0, p1, p2}), lo = std::min({p0, p1, p2});
    // Along +n (from A towards B) A's reach beyond B's near side: with the triangle as
    // A, h_T(n) + h_box(-n) = hi + box; along -n, box - lo.  With the box as A the same
    // two values, the other way round.
    for (const double sign : {1.0, -1.0}) {
      const double f = (sign > 0) == triangle_is_a ? hi + box : box - lo;
      if (!(f > 0)) return false;  // separated (or touching) along this axis
      if (!(f < least)) continue;
      least = f;
      const Vector3d m = sign * n;  // from A towards B
      // The triangle's support along d: its first farthest vertex (the same for the same d).
      auto triangle_support = [&](const Vector3d& d) {
        const double q0 = d.dot(v[0]), q1 = d.dot(v[1]), q2 = d.dot(v[2]);
        return q0 >= q1 && q0 >= q2 ? v[0] : (q1 >= q2 ? v[1] : v[2]);
      };
      auto box_support = [&](const Vector3d& d) {
        return Vector3d(d.x() < 0 ? -half.x() : half.x(), d.y() < 0 ? -half.y() : half.y(),
                        d.z() < 0 ? -half.z() : half.z());
      };
      const Vector3d sa = triangle_is_a ? triangle_support(m) : box_support(m);
      const Vector3d sb = triangle_is_a ? box_support(-m) : triangle_support(-m);
      out.distance = -f;
      out.normal = m;
      if (face_of_a[k]) {
        out.on_b = sb;
        out.on_a = sb + f * m;
      } else {
        out.on_a = sa;
        out.on_b = sa - f * m;
      }
    }
  }
  return count > 0;
}

// triangle_in_box for a triangle whose least overlap is known to be along a face normal
// of the box (see face_wins below): the six face overlaps alone, compared in the same
// order with the same arithmetic (along a unit axis the projections and the box's reach
// are exact), so the same result.
// `face` is set to which face's normal and which vertex give the contact (the same
// vertex moved to the same face gives the same point), as 6 * vertex + 2 * axis + side.
bool triangle_in_box_by_faces(const std::array<Vector3d, 3>& v, const Vector3d& half, bool triangle_is_a,
                              ContactPoint& out, int& face) {
  double least = std::numeric_limits<double>::infinity();
  int axis = 0;
  double direction = 1;
  for (int i = 0; i < 3; ++i) {
    const double hi = std::max({v[0][i], v[1][i], v[2][i]}), lo = std::min({v[0][i], v[1][i], v[2][i]});
    for (const double sign : {1.0, -1.0}) {
      const double f = (sign > 0) == triangle_is_a ? hi + half[i] : half[i] - lo;
      if (!(f > 0)) return false;
      if (f < least) {
        least = f;
        axis = i;
        direction = sign;
      }
    }
  }
  // The support points along m = direction * e_axis, as triangle_in_box picks them.
  const Vector3d m = direction * Vector3d::Unit(axis);
  auto triangle_support = [&](double d) {
    const double q0 = d * v[0][axis], q1 = d * v[1][axis], q2 = d * v[2][axis];
    return q0 >= q1 && q0 >= q2 ? 0 : (q1 >= q2 ? 1 : 2);
  };
  out.distance = -least;
  out.normal = m;
  int vertex = 0;
  if (!triangle_is_a) {  // a face normal of side A (the box): B's point moved by the depth
    vertex = triangle_support(-direction);
    out.on_b = v[static_cast<std::size_t>(vertex)];
    out.on_a = out.on_b + least * m;
  } else {
    vertex = triangle_support(direction);
    out.on_a = v[static_cast<std::size_t>(vertex)];
    out.on_b = out.on_a - least * m;
  }
  face = 6 * vertex + 2 * axis + (direction > 0 ? 1 : 0);
  return true;
}

// Whether every triangle within a node (its oriented box within centre ± reach in the
// box's frame) has its least overlap with the box along a face normal of the box, so
// that triangle_in_box_by_faces gives its contact.  Along any unit n the overlap of a
// triangle and the box is at least |n_j| overlap_j + (sum_{i != j} |n_i|) g, for any
// axis j, with g the least depth in the box of its vertices along the other axes
// (half_i - |v_i|): the box's reach along n is sum_i half_i |n_i|, and a vertex's
// projection splits the same way.  With g at least the least face overlap (at most the
// node's bound min_k (half_k + reach_k - |centre_k|)), n's overlap is at least the least
// face overlap, equal only along a face normal itself, which is tested first and kept
// on a tie.  `margin` covers the rounding of the node's box.  (To rounding only: a
// triangle's normal or edge cross lying within about 1e-14 of a face normal, not on it,
// could still come out lower in the 13-axis test and take a corner of the box as its
// witness there; none did in the 23k-query comparison of bench/contact's poses.)
bool face_wins(const Vector3d& centre, const Vector3d& reach, const Vector3d& half, double margin) {
  const Vector3d lateral = half - centre.cwiseAbs() - reach;  // the least depths along each axis
  const double depth = (half + reach - centre.cwiseAbs()).minCoeff();
  int j = 0;
  lateral.minCoeff(&j);
  double g = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
    if (i != j) g = std::min(g, lateral[i]);
  return g >= depth + margin;
}

}  // namespace

std::vector<ContactPoint> mesh_box_contacts(const fcl::BVHModel<fcl::OBBRSSd>& mesh,
                                            const Eigen::Isometry3d& mesh_pose,
                                            const Eigen::Vector3d& box_size,
                                            const Eigen::Isometry3d& box_pose, bool mesh_is_a, bool distinct) {
  if (mesh.getNumBVs() == 0) return {};
  const Eigen::Isometry3d mesh_in_box = box_pose.inverse() * mesh_pose;
  const Vector3d half = 0.5 * box_size;
  // 1e-9 of the scene's size: far above the rounding of a node's box in the box's frame.
  const fcl::OBBd& root = mesh.getBV(0).bv.obb;
  const double margin = 1e-9 * (box_pose.translation().norm() + half.norm() + mesh_pose.translation().norm() +
                                (mesh_in_box * root.To).norm() + root.extent.norm());
  // Each node's oriented box, seen in the box's frame as its centre and its reach along
  // the box's axes (the half extents of its bounding box there): apart from the box along
  // an axis, nothing below it can meet the box; inside the box along all three, every
  // triangle below does, and the nodes below need no test.  (A node that is apart only
  // along another axis is walked down: its triangles' own test rejects them.)  Below a
  // node where a face of the box wins (face_wins), the triangles take the six face
  // overlaps only.
  struct Entry {
    int id;
    bool inside;
    bool by_faces;
  };
  thread_local std::vector<Entry> stack;
  stack.assign(1, {0, false, false});
  // Each vertex in the box's frame once per call (a vertex is shared by about six
  // triangles): `vertex_call[i]` says which call `in_box[i]` is of.
  thread_local std::vector<Vector3d> in_box;
  thread_local std::vector<std::uint64_t> vertex_call;
  thread_local std::uint64_t call = 0;
  ++call;
  const auto num_vertices = static_cast<std::size_t>(mesh.num_vertices);
  // Which vertex has been given moved to which face in this call (distinct).
  thread_local std::vector<std::uint64_t> given_call;
  if (vertex_call.size() < num_vertices) {
    vertex_call.resize(num_vertices, 0);
    in_box.resize(num_vertices);
    given_call.resize(6 * num_vertices, 0);
  }
  auto vertex = [&](std::size_t i) -> const Vector3d& {
    if (vertex_call[i] != call) {
      vertex_call[i] = call;
      in_box[i] = mesh_in_box * mesh.vertices[i];
    }
    return in_box[i];
  };
  thread_local std::vector<ContactPoint> found;
  found.clear();
  // A leaf's oriented box holds its triangle (to rounding): the triangle's own bounding
  // box stands in for it, and the oriented box is tested as above only where the
  // triangle comes within the margin of being apart.
  auto apart = [&](const fcl::OBBd& obb) {
    const Vector3d centre = mesh_in_box * obb.To;
    const Vector3d reach = (mesh_in_box.linear() * obb.axis).cwiseAbs() * obb.extent;
    return ((centre.cwiseAbs() - reach).array() > half.array()).any();
  };
  while (!stack.empty()) {
    const Entry entry = stack.back();
    stack.pop_back();
    const auto& node = mesh.getBV(entry.id);
    // The node's links read directly (FCL's accessors are out-of-line calls): a leaf's
    // first_child is -(its triangle + 1), an inner node's children first_child and the next.
    if (node.first_child >= 0) {
      bool inside = entry.inside;
      bool by_faces = entry.by_faces;
      if (!inside || !by_faces) {
        const fcl::OBBd& obb = node.bv.obb;
        const Vector3d centre = mesh_in_box * obb.To;
        const Vector3d reach = (mesh_in_box.linear() * obb.axis).cwiseAbs() * obb.extent;
        if (!inside) {
          if (((centre.cwiseAbs() - reach).array() > half.array()).any()) continue;
          inside = ((centre.cwiseAbs() + reach).array() <= half.array()).all();
        }
        by_faces = face_wins(centre, reach, half, margin);
      }
      stack.push_back({node.first_child, inside, by_faces});
      stack.push_back({node.first_child + 1, inside, by_faces});
      continue;
    }
    const fcl::Triangle& t = mesh.tri_indices[-(node.first_child + 1)];
    const std::array<std::size_t, 3> ids{t[0], t[1], t[2]};
    const std::array<Vector3d, 3> v{vertex(ids[0]), vertex(ids[1]), vertex(ids[2])};
    const Vector3d lo = v[0].cwiseMin(v[1]).cwiseMin(v[2]), hi = v[0].cwiseMax(v[1]).cwiseMax(v[2]);
    const Vector3d centre = 0.5 * (lo + hi), reach = 0.5 * (hi - lo);
    if (!entry.inside) {
      if (((centre.cwiseAbs() - reach).array() > half.array() + margin).any()) continue;
      if (((centre.cwiseAbs() - reach).array() > half.array() - margin).any() && apart(node.bv.obb)) continue;
    }
    const bool by_faces = entry.by_faces || face_wins(centre, reach, half, margin);
    ContactPoint p;
    if (by_faces) {
      int face = 0;
      if (!triangle_in_box_by_faces(v, half, mesh_is_a, p, face)) continue;
      if (distinct) {
        // The triangle's vertex `face / 6` moved to its face: given once.
        const std::size_t key = 6 * ids[static_cast<std::size_t>(face / 6)] + static_cast<std::size_t>(face % 6);
        if (given_call[key] == call) continue;
        given_call[key] = call;
      }
    } else if (!triangle_in_box(v, half, mesh_is_a, p)) {
      continue;
    }
    p.on_a = box_pose * p.on_a;
    p.on_b = box_pose * p.on_b;
    p.normal = box_pose.linear() * p.normal;
    found.push_back(p);
  }
  return {found.begin(), found.end()};
}

bool mesh_box_distance_by_face(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Eigen::Isometry3d& mesh_pose,
                               const Eigen::Vector3d& box_size, const Eigen::Isometry3d& box_pose,
                               bool mesh_is_a, ContactPoint& out) {
  if (mesh.getNumBVs() == 0 || mesh.num_vertices == 0) return false;
  const Eigen::Isometry3d mesh_in_box = box_pose.inverse() * mesh_pose;
  const Vector3d half = 0.5 * box_size;
  // A node's oriented box in the box's frame: its centre and its reach along each axis.
  auto reach = [&](const fcl::OBBd& obb, Vector3d& centre) {
    centre = mesh_in_box * obb.To;
    const Eigen::Matrix3d axes = mesh_in_box.linear() * obb.axis;
    return Vector3d(axes.cwiseAbs() * obb.extent);
  };
  // The face: the axis and side the root's box lies farthest out of, relative to the half
  // extents.
  Vector3d centre;
  reach(mesh.getBV(0).bv.obb, centre);
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(centre[i]) / half[i] > std::abs(centre[axis]) / half[axis]) axis = i;
  const double side = centre[axis] < 0 ? -1.0 : 1.0;
  // Height above the face plane: side * x[axis] - half[axis].
  double least = std::numeric_limits<double>::infinity();
  Vector3d lowest = Vector3d::Zero();
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const auto& node = mesh.getBV(id);
    const Vector3d r = reach(node.bv.obb, centre);
    if (side * centre[axis] - r[axis] - half[axis] >= least) continue;  // nothing lower inside
    if (!node.isLeaf()) {
      // The child whose box reaches lower first (pushed last).
      Vector3d cl, cr;
      const Vector3d rl = reach(mesh.getBV(node.leftChild()).bv.obb, cl);
      const Vector3d rr = reach(mesh.getBV(node.rightChild()).bv.obb, cr);
      const double low_l = side * cl[axis] - rl[axis], low_r = side * cr[axis] - rr[axis];
      if (low_l <= low_r) {
        stack.push_back(node.rightChild());
        stack.push_back(node.leftChild());
      } else {
        stack.push_back(node.leftChild());
        stack.push_back(node.rightChild());
      }
      continue;
    }
    const fcl::Triangle& t = mesh.tri_indices[node.primitiveId()];
    for (int k = 0; k < 3; ++k) {
      const Vector3d v = mesh_in_box * mesh.vertices[t[k]];
      const double height = side * v[axis] - half[axis];
      if (height < least) {
        least = height;
        lowest = v;
      }
    }
  }
  if (!(least > 0)) return false;
  // The lowest vertex's distance from the box: equal to its height when it lies over the
  // face.
  const double above = (lowest.cwiseAbs() - half).cwiseMax(0.0).norm();
  const double rounding = 64 * std::numeric_limits<double>::epsilon() * (lowest.norm() + half.norm());
  if (!(above <= least + rounding)) return false;
  Vector3d foot = lowest;
  foot[axis] = side * half[axis];
  const Vector3d outward = side * box_pose.linear().col(axis);
  out.distance = least;
  out.on_a = box_pose * (mesh_is_a ? lowest : foot);
  out.on_b = box_pose * (mesh_is_a ? foot : lowest);
  out.normal = mesh_is_a ? Vector3d(-outward) : outward;
  return true;
}

}  // namespace bondsim::geometry
