#pragma once
// A chain (or tree) of rigid links joined by revolute joints, with the independent
// dynamics the multibody tests compare the engine against:
//   - rne_torques: recursive Newton-Euler inverse dynamics (Luh, Walker, Paul 1980),
//     written in world coordinates;
//   - mass_matrix / gravity_torques / energies: the Lagrangian ingredients built from
//     geometric Jacobians, a second formulation used to check the first (see
//     tests/multibody/test_ref_rigid_chain.cpp).
//
// Conventions ("base axes at the zero pose", as the paper's Table 4 and the part meshes):
// every link frame has its origin at its joint and, at q = 0, the orientation of the
// base frame.  Joint i sits at `offset` from its parent's joint origin (in the parent's
// frame) and turns the link about `axis` (a unit vector in the parent's frame, which at
// the joint equals the link's own frame).  A link's centre of mass `com` and inertia
// `inertia` (about the centre of mass) are given in the link's frame; at q = 0 these are
// base axes, which is what `bondsim info --json` reports.
//
// Joint torque tau_i is the torque the drive of joint i applies to link i (and, by
// reaction, -tau_i to its parent), positive about +axis.

#include <cstddef>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

namespace bondsim::testing {

struct RevoluteLink {
  int parent = -1;                                 // index of the parent link; -1 = fixed base
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // joint origin in the parent's frame, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // joint axis (unit) in the parent's frame
  double mass = 0.0;                                 // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     // centre of mass in the link's frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); // about the centre of mass, link axes, kg m^2
};

struct RevoluteChain {
  std::vector<RevoluteLink> links;                    // parents before children
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // acceleration of gravity, base frame, m/s^2

  std::size_t size() const { return links.size(); }
  void validate() const {
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (links[i].parent >= static_cast<int>(i))
        throw std::invalid_argument("RevoluteChain: a link's parent must come before it");
      if (std::abs(links[i].axis.norm() - 1.0) > 1e-12)
        throw std::invalid_argument("RevoluteChain: joint axes must be unit vectors");
    }
  }
};

// World-frame pose of every link for joint angles q.
struct ChainPose {
  std::vector<Eigen::Matrix3d> R;     // link orientation (columns: link axes in base)
  std::vector<Eigen::Vector3d> p;     // joint origin
  std::vector<Eigen::Vector3d> z;     // joint axis in base
  std::vector<Eigen::Vector3d> c;     // centre of mass in base
};

inline Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

inline ChainPose chain_pose(const RevoluteChain& chain, const Eigen::VectorXd& q) {
  chain.validate();
  const std::size_t n = chain.size();
  if (static_cast<std::size_t>(q.size()) != n) throw std::invalid_argument("chain_pose: q size");
  ChainPose pose;
  pose.R.resize(n);
  pose.p.resize(n);
  pose.z.resize(n);
  pose.c.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RevoluteLink& L = chain.links[i];
    const Eigen::Matrix3d Rp =
        L.parent < 0 ? Eigen::Matrix3d::Identity() : pose.R[static_cast<std::size_t>(L.parent)];
    const Eigen::Vector3d pp =
        L.parent < 0 ? Eigen::Vector3d::Zero() : pose.p[static_cast<std::size_t>(L.parent)];
    pose.R[i] = Rp * axis_rotation(L.axis, q[static_cast<Eigen::Index>(i)]);
    pose.p[i] = pp + Rp * L.offset;
    pose.z[i] = Rp * L.axis;
    pose.c[i] = pose.p[i] + pose.R[i] * L.com;
  }
  return pose;
}

// A point given in link i's frame, in base coordinates.
inline Eigen::Vector3d chain_point(const RevoluteChain& chain, const Eigen::VectorXd& q,
                                   std::size_t link, const Eigen::Vector3d& local) {
  const ChainPose pose = chain_pose(chain, q);
  return pose.p.at(link) + pose.R.at(link) * local;
}

// What each joint transmits: the force f and the moment m (about the joint origin)
// that link i receives from its parent, in base coordinates.
struct JointWrenches {
  std::vector<Eigen::Vector3d> force, moment;
};

// Recursive Newton-Euler for (q, qd, qdd), gravity included.  Forward pass: angular
// velocity/acceleration and the linear acceleration of each joint origin, starting from
// a base accelerating at -gravity (which puts gravity into every link's inertial
// force).  Backward pass: the force and moment each link receives from its parent at
// its joint origin.
inline JointWrenches rne_wrenches(const RevoluteChain& chain, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const std::size_t n = chain.size();
  if (static_cast<std::size_t>(qd.size()) != n || static_cast<std::size_t>(qdd.size()) != n)
    throw std::invalid_argument("rne_wrenches: state sizes");
  const ChainPose pose = chain_pose(chain, q);
  std::vector<Eigen::Vector3d> w(n), dw(n), a(n), F(n), N(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RevoluteLink& L = chain.links[i];
    const auto ix = static_cast<Eigen::Index>(i);
    Eigen::Vector3d wp = Eigen::Vector3d::Zero(), dwp = Eigen::Vector3d::Zero();
    Eigen::Vector3d ap = -chain.gravity, pp = Eigen::Vector3d::Zero();
    if (L.parent >= 0) {
      const auto pi = static_cast<std::size_t>(L.parent);
      wp = w[pi];
      dwp = dw[pi];
      ap = a[pi];
      pp = pose.p[pi];
    }
    const Eigen::Vector3d d = pose.p[i] - pp;
    w[i] = wp + pose.z[i] * qd[ix];
    dw[i] = dwp + pose.z[i] * qdd[ix] + wp.cross(pose.z[i] * qd[ix]);
    a[i] = ap + dwp.cross(d) + wp.cross(wp.cross(d));
    const Eigen::Vector3d r = pose.c[i] - pose.p[i];
    const Eigen::Vector3d ac = a[i] + dw[i].cross(r) + w[i].cross(w[i].cross(r));
    const Eigen::Matrix3d Iw = pose.R[i] * L.inertia * pose.R[i].transpose();
    F[i] = L.mass * ac;
    N[i] = Iw * dw[i] + w[i].cross(Iw * w[i]);
  }
  JointWrenches out;
  out.force.assign(n, Eigen::Vector3d::Zero());
  out.moment.assign(n, Eigen::Vector3d::Zero());
  auto& f = out.force;
  auto& m = out.moment;
  for (std::size_t k = n; k-- > 0;) {
    f[k] += F[k];
    m[k] += N[k] + (pose.c[k] - pose.p[k]).cross(F[k]);
    const int parent = chain.links[k].parent;
    if (parent >= 0) {
      const auto pi = static_cast<std::size_t>(parent);
      f[pi] += f[k];
      m[pi] += m[k] + (pose.p[k] - pose.p[pi]).cross(f[k]);
    }
  }
  return out;
}

// Joint torques: the axis component of each joint's moment.
inline Eigen::VectorXd rne_torques(const RevoluteChain& chain, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const JointWrenches jw = rne_wrenches(chain, q, qd, qdd);
  const ChainPose pose = chain_pose(chain, q);
  Eigen::VectorXd tau(static_cast<Eigen::Index>(chain.size()));
  for (std::size_t i = 0; i < chain.size(); ++i)
    tau[static_cast<Eigen::Index>(i)] = pose.z[i].dot(jw.moment[i]);
  return tau;
}

// Is link j on the path from the base to link i (j == i included)?
inline bool chain_supports(const RevoluteChain& chain, std::size_t j, std::size_t i) {
  for (int k = static_cast<int>(i); k >= 0; k = chain.links[static_cast<std::size_t>(k)].parent)
    if (static_cast<std::size_t>(k) == j) return true;
  return false;
}

// Geometric Jacobians of link i's centre of mass: v_c = Jv qd, omega = Jw qd.
inline void com_jacobians(const RevoluteChain& chain, const ChainPose& pose, std::size_t i,
                          Eigen::MatrixXd& Jv, Eigen::MatrixXd& Jw) {
  const auto n = static_cast<Eigen::Index>(chain.size());
  Jv = Eigen::MatrixXd::Zero(3, n);
  Jw = Eigen::MatrixXd::Zero(3, n);
  for (std::size_t j = 0; j < chain.size(); ++j) {
    if (!chain_supports(chain, j, i)) continue;
    const auto jx = static_cast<Eigen::Index>(j);
    Jw.col(jx) = pose.z[j];
    Jv.col(jx) = pose.z[j].cross(pose.c[i] - pose.p[j]);
  }
}

// Joint-space mass matrix M(q) = sum_i m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i.
inline Eigen::MatrixXd mass_matrix(const RevoluteChain& chain, const Eigen::VectorXd& q) {
  const ChainPose pose = chain_pose(chain, q);
  const auto n = static_cast<Eigen::Index>(chain.size());
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd Jv, Jw;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    com_jacobians(chain, pose, i, Jv, Jw);
    const Eigen::Matrix3d Iw = pose.R[i] * chain.links[i].inertia * pose.R[i].transpose();
    M += chain.links[i].mass * Jv.transpose() * Jv + Jw.transpose() * Iw * Jw;
  }
  return M;
}

inline double kinetic_energy(const RevoluteChain& chain, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd) {
  return 0.5 * qd.dot(mass_matrix(chain, q) * qd);
}

// Potential energy in the uniform gravity field: V = -sum m_i g . c_i.
inline double potential_energy(const RevoluteChain& chain, const Eigen::VectorXd& q) {
  const ChainPose pose = chain_pose(chain, q);
  double V = 0.0;
  for (std::size_t i = 0; i < chain.size(); ++i)
    V -= chain.links[i].mass * chain.gravity.dot(pose.c[i]);
  return V;
}

// Forward dynamics qdd = M^-1 (tau - b) with the bias b = rne(q, qd, 0).
inline Eigen::VectorXd forward_dynamics(const RevoluteChain& chain, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  const Eigen::VectorXd bias = rne_torques(chain, q, qd, Eigen::VectorXd::Zero(q.size()));
  return mass_matrix(chain, q).ldlt().solve(tau - bias);
}

}  // namespace bondsim::testing
