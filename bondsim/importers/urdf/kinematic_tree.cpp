#include "bondsim/importers/urdf/kinematic_tree.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <map>

namespace bondsim::importers::urdf {

std::vector<std::size_t> Tree::independent() const {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].index > 0) out.push_back(j);
  }
  std::sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) { return joints[a].index < joints[b].index; });
  return out;
}

std::vector<std::size_t> Tree::leaf_links() const {
  std::vector<bool> has_child(document.links.size(), false);
  std::map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < document.links.size(); ++i) by_name[document.links[i].name] = i;
  for (const auto& j : document.joints) has_child[by_name.at(j.parent)] = true;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < has_child.size(); ++i) {
    if (!has_child[i]) out.push_back(i);
  }
  return out;
}

const MergedLink& Tree::placement(std::size_t link, std::size_t* body) const {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (const auto& m : bodies[b].links) {
      if (m.link == link) {
        if (body != nullptr) *body = b;
        return m;
      }
    }
  }
  throw std::logic_error("link " + std::to_string(link) + " is in no body");
}

namespace {

bool movable(JointType t) { return t != JointType::fixed; }

// The link's mass properties in the body frame, added to the body's.
void add_mass(Body& body, const Link& link, const Eigen::Isometry3d& in_body) {
  if (!link.inertial || link.inertial->mass == 0.0) return;
  const Inertial& in = *link.inertial;
  const Eigen::Isometry3d com_frame = in_body * in.origin;
  const Eigen::Vector3d c = com_frame.translation();
  const Eigen::Matrix3d I = com_frame.linear() * in.inertia * com_frame.linear().transpose();
  const double m = body.mass + in.mass;
  const Eigen::Vector3d com = (body.mass * body.com + in.mass * c) / m;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  body.inertia = body.inertia + shift(body.mass, body.com - com) + I + shift(in.mass, c - com);
  body.mass = m;
  body.com = com;
}

void check_inertia(const Link& link) {
  if (!link.inertial || link.inertial->mass == 0.0) return;
  const Eigen::Matrix3d& I = link.inertial->inertia;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d l = eig.eigenvalues();
  if (!(l.minCoeff() > 0.0)) {
    char text[160];
    std::snprintf(text, sizeof text, "eigenvalues %.6g, %.6g, %.6g kg m^2", l[0], l[1], l[2]);
    throw SourceError(link.inertial->where, "found an inertia that is not positive definite in link '" + link.name +
                                                "' (" + text + "), expected a symmetric positive definite tensor");
  }
}

}  // namespace

Tree build_tree(Document document) {
  Tree tree;
  tree.document = std::move(document);
  const Document& doc = tree.document;
  std::map<std::string, std::size_t> link_index;
  for (std::size_t i = 0; i < doc.links.size(); ++i) link_index[doc.links[i].name] = i;

  // Parent joint of every link; children of every link (file order).
  std::vector<std::optional<std::size_t>> parent_joint(doc.links.size());
  std::vector<std::vector<std::size_t>> child_joints(doc.links.size());
  for (std::size_t j = 0; j < doc.joints.size(); ++j) {
    const Joint& joint = doc.joints[j];
    for (const std::string* name : {&joint.parent, &joint.child}) {
      if (!link_index.count(*name)) {
        throw SourceError(joint.where, "joint '" + joint.name + "' names link '" + *name +
                                           "', expected a link of the robot");
      }
    }
    const std::size_t child = link_index.at(joint.child);
    if (parent_joint[child]) {
      const Joint& first = doc.joints[*parent_joint[child]];
      throw SourceError(joint.where, "link '" + joint.child + "' reached twice, by joint '" + first.name +
                                         "' and by joint '" + joint.name +
                                         "', expected each link to be the child of one joint (a tree)",
                        {"joint '" + first.name + "' is at " + format_line_column(first.where)});
    }
    parent_joint[child] = j;
    child_joints[link_index.at(joint.parent)].push_back(j);
  }
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < doc.links.size(); ++i) {
    if (!parent_joint[i]) roots.push_back(i);
  }
  if (roots.empty()) {
    throw SourceError(doc.joints.front().where,
                      "a kinematic loop: every link is the child of a joint, expected a root link (a tree)");
  }
  if (roots.size() > 1) {
    throw SourceError(doc.links[roots[1]].where, "found a second root link '" + doc.links[roots[1]].name +
                                                     "' (the child of no joint), expected one tree with root '" +
                                                     doc.links[roots[0]].name + "'");
  }
  for (const Link& link : doc.links) check_inertia(link);

  // Walk from the root: fixed joints extend the current body, movable ones start one.
  std::vector<bool> reached(doc.links.size(), false);
  std::map<std::string, std::size_t> movable_of_urdf;
  struct Pending {
    std::size_t link;
    std::size_t body;
    Eigen::Isometry3d in_body;
  };
  tree.bodies.push_back(Body{doc.links[roots[0]].name, {}, 0.0, {}, {}, std::nullopt, {}});
  std::vector<Pending> stack{{roots[0], 0, Eigen::Isometry3d::Identity()}};
  // Movable joints met while walking, started as bodies in the order met (depth first,
  // children in file order): parents always come before children.
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    reached[p.link] = true;
    Body& body = tree.bodies[p.body];
    body.links.push_back({p.link, p.in_body});
    add_mass(body, doc.links[p.link], p.in_body);
    const auto& children = child_joints[p.link];
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      const Joint& joint = doc.joints[*it];
      const std::size_t child = link_index.at(joint.child);
      if (!movable(joint.type)) {
        stack.push_back({child, p.body, p.in_body * joint.origin});
        continue;
      }
      if (joint.type == JointType::floating && (p.body != 0 || children.size() > 1)) {
        throw SourceError(joint.where, "found a floating joint '" + joint.name +
                                           "' that is not the root link's only joint, expected a floating joint "
                                           "only between the root link and the base (a free base)");
      }
      if (joint.type == JointType::floating) tree.floating_base = true;
      MovableJoint mj;
      mj.urdf = *it;
      mj.name = joint.name;
      mj.type = joint.type;
      mj.parent = p.body;
      mj.origin = p.in_body * joint.origin;
      mj.axis = joint.axis.normalized();
      mj.limit = joint.limit;
      mj.damping = joint.damping;
      mj.friction = joint.friction;
      tree.joints.push_back(mj);
      movable_of_urdf[joint.name] = tree.joints.size() - 1;
      // The child body is created when its link is popped; remember where.
      tree.bodies.push_back(Body{joint.child, {}, 0.0, {}, {}, tree.joints.size() - 1, {}});
      tree.joints.back().child = tree.bodies.size() - 1;
      tree.bodies[p.body].child_joints.push_back(tree.joints.size() - 1);
      stack.push_back({child, tree.bodies.size() - 1, Eigen::Isometry3d::Identity()});
    }
  }
  for (std::size_t i = 0; i < doc.links.size(); ++i) {
    if (!reached[i]) {
      const Joint& joint = doc.joints[*parent_joint[i]];
      throw SourceError(joint.where, "a kinematic loop through link '" + doc.links[i].name + "' and joint '" +
                                         joint.name + "': no path from the root '" + doc.links[roots[0]].name +
                                         "' reaches it, expected a tree");
    }
  }
  // The stack visits a movable joint's subtree after the bodies pushed before it, so
  // bodies were appended in an order where parents precede children; the joints are
  // reordered to URDF order for numbering.
  std::vector<std::size_t> order(tree.joints.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return tree.joints[a].urdf < tree.joints[b].urdf; });
  std::vector<std::size_t> new_of_old(order.size());
  std::vector<MovableJoint> sorted;
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_of_old[order[k]] = k;
    sorted.push_back(tree.joints[order[k]]);
  }
  tree.joints = std::move(sorted);
  for (auto& body : tree.bodies) {
    if (body.joint) body.joint = new_of_old[*body.joint];
    for (auto& c : body.child_joints) c = new_of_old[c];
    std::sort(body.child_joints.begin(), body.child_joints.end());
  }
  for (auto& [name, j] : movable_of_urdf) j = new_of_old[j];

  for (auto& mj : tree.joints) {
    const Joint& joint = doc.joints[mj.urdf];
    const Body& child = tree.bodies[mj.child];
    if (!(child.mass > 0.0)) {
      throw SourceError(joint.where, "joint '" + joint.name + "' moves link '" + child.name +
                                         "', which has no mass (no <inertial> with mass > 0 on it or on links "
                                         "fixed to it), expected a body with mass (massless links are merged "
                                         "only through fixed joints)");
    }
    if (joint.mimic) {
      auto it = movable_of_urdf.find(joint.mimic->joint);
      if (it == movable_of_urdf.end()) {
        throw SourceError(joint.mimic->where, "joint '" + joint.name + "' mimics '" + joint.mimic->joint +
                                                  "', expected a movable joint of the robot");
      }
      if (doc.joints[tree.joints[it->second].urdf].mimic) {
        throw SourceError(joint.mimic->where, "joint '" + joint.name + "' mimics '" + joint.mimic->joint +
                                                  "', itself a mimic joint, expected an independent joint");
      }
      mj.leader = it->second;
      mj.multiplier = joint.mimic->multiplier;
      mj.offset = joint.mimic->offset;
    }
  }
  int next = 1;
  for (auto& mj : tree.joints) {
    if (!mj.leader && mj.type != JointType::floating) mj.index = next++;
  }
  return tree;
}

}  // namespace bondsim::importers::urdf
