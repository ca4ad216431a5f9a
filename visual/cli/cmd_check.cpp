// `bondsim-visual check SCRIPT [--parts DIR]...`: loads the script (so every error a
// script can have is found) and prints what it built: the system, joints, bodies,
// parts with triangle counts, probes.  Exit 0 when the script is sound.

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "visual/cli/commands.h"
#include "visual/cli/number_format.h"
#include "visual/cli/scene_options.h"

namespace bondsim::visual::cli {

namespace {

// Rotations built from degrees leave ~1e-16 where a 0 was meant; print that as 0.
double tidy(double v) { return std::abs(v) < 1e-12 ? 0.0 : v; }

std::string vec(const Eigen::Vector3d& v) {
  return "(" + short_number(tidy(v.x())) + ", " + short_number(tidy(v.y())) + ", " +
         short_number(tidy(v.z())) + ")";
}

// "(150, 0, 486.5) mm" and, when it turns, where its axes point.
std::string placement(const Eigen::Isometry3d& T) {
  std::string s = vec(T.translation()) + " mm";
  const Eigen::Matrix3d R = T.linear();
  if (!R.isIdentity(1e-12))
    s += ", axes x " + vec(R.col(0)) + " y " + vec(R.col(1)) + " z " + vec(R.col(2));
  return s;
}

// "1 joint", "2 joints".
std::string count(std::size_t n, const std::string& one, const std::string& many = "") {
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

const char* axis_name(const Eigen::Vector3d& a) {
  if (a == Eigen::Vector3d::UnitX()) return "x";
  if (a == Eigen::Vector3d::UnitY()) return "y";
  return "z";
}

// The size of one script unit (a degree or a mm) in scene units.
double script_unit(const Joint& j) { return j.type == JointType::Revolute ? std::numbers::pi / 180.0 : 1.0; }

std::string joint_value(const Joint& j, double v) {
  const bool rev = j.type == JointType::Revolute;
  return short_number(rev ? v * 180.0 / std::numbers::pi : v) + (rev ? " deg" : " mm");
}

void print(const Scene& scene, std::ostream& out) {
  std::size_t triangles = 0;
  for (const auto& b : scene.bodies)
    for (const auto& m : b.meshes) triangles += m.triangle_count();
  out << "script " << scene.source_file << '\n';
  out << "system " << scene.system_name << ": " << count(scene.bodies.size(), "body", "bodies")
      << ", " << count(scene.joints.size(), "joint")
      << (pose_size(scene) != scene.joints.size() ? " (" + std::to_string(pose_size(scene)) + " independent)" : "")
      << ", " << count(scene.parts.size(), "part")
      << ", " << count(scene.probes.size(), "probe") << ", " << count(triangles, "triangle") << '\n';
  out << "  model frame in the viewer frame: origin " << placement(scene.system) << '\n';
  out << "joints\n";
  for (const auto& j : scene.joints) {
    out << "  " << j.index << ' ' << (j.type == JointType::Revolute ? "revolute about " : "prismatic along ")
        << axis_name(j.axis) << ", frame at " << placement(j.offset) << " in body " << j.parent;
    if (j.follows != 0) {
      // times in script units (deg or mm of this joint per deg or mm of its leader).
      const Joint& leader = scene.joints[static_cast<std::size_t>(j.follows) - 1];
      out << ", follows joint " << j.follows << " times "
          << short_number(j.times * script_unit(leader) / script_unit(j)) << " plus " << joint_value(j, j.plus);
    }
    out << ", initial " << joint_value(j, j.initial) << ", limit "
        << (j.limit > 0 ? "+-" + joint_value(j, j.limit) : std::string("none")) << '\n';
  }
  out << "bodies\n";
  for (const auto& b : scene.bodies) {
    std::size_t t = 0;
    for (const auto& m : b.meshes) t += m.triangle_count();
    out << "  " << b.index << ' ' << b.name << ": " << count(b.meshes.size(), "mesh", "meshes")
        << ", " << count(t, "triangle") << ", ";
    if (b.rendered)
      out << "color " << short_number(b.color.x()) << ' ' << short_number(b.color.y()) << ' '
          << short_number(b.color.z()) << '\n';
    else
      out << "not rendered\n";
  }
  out << "parts\n";
  for (const auto& p : scene.parts)
    out << "  " << p.name << ": " << count(p.triangles, "triangle") << ", scale " << short_number(p.scale)
        << ", " << p.path << '\n';
  out << "probes\n";
  for (const auto& p : scene.probes)
    out << "  " << p.name << ": in body " << p.body << " (" << scene.bodies[static_cast<std::size_t>(p.body)].name
        << ") at " << vec(p.local.translation()) << " mm, reported in body " << p.refer << " ("
        << scene.bodies[static_cast<std::size_t>(p.refer)].name << ")\n";
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto opts = std::make_shared<SceneOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "load a scene script and print its model: bodies, joints, parts, probes");
  add_scene_options(*sub, *opts);
  sub->callback([opts] {
    const Scene scene = load_scene_or_throw(*opts);
    print(scene, std::cout);
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("check: writing standard output failed");
  });
}

}  // namespace bondsim::visual::cli
