#include "bondsim/multibody/body_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "diagnostics/source_error.h"

namespace bondsim::multibody {

namespace {

const dae::Annotation::Value& field(const dae::Annotation& a, const std::string& name) {
  const auto it = a.fields.find(name);
  if (it == a.fields.end())
    throw SourceError(a.where, "found a rigid_body annotation of " + a.path + " without field " + name +
                                       ", expected joint, mass_kg, com_m, inertia_kgm2 and gravity_mps2");
  return it->second;
}

double number(const dae::Annotation& a, const std::string& name) {
  const auto& v = field(a, name);
  if (const double* d = std::get_if<double>(&v)) return *d;
  throw SourceError(a.where, "found field " + name + " of the rigid_body annotation of " + a.path +
                                     " not a number, expected a number");
}

std::vector<double> matrix(const dae::Annotation& a, const std::string& name, int rows, int cols) {
  const auto& v = field(a, name);
  const auto* m = std::get_if<dae::Annotation::Matrix>(&v);
  if (!m || m->rows != rows || m->cols != cols)
    throw SourceError(a.where, "found field " + name + " of the rigid_body annotation of " + a.path +
                                       " of the wrong shape, expected a " + std::to_string(rows) + "x" +
                                       std::to_string(cols) + (cols == 1 ? " vector" : " matrix"));
  return m->values;
}

}  // namespace

std::vector<RigidBodyInfo> rigid_bodies(const dae::System& sys) {
  std::vector<RigidBodyInfo> out;
  for (const auto& a : sys.annotations) {
    if (a.kind != "rigid_body") continue;
    RigidBodyInfo b;
    b.name = a.path;
    const double joint = number(a, "joint");
    if (!(joint >= 0.0 && joint == std::floor(joint)))
      throw SourceError(a.where, "found joint " + std::to_string(joint) + " in the rigid_body annotation of " +
                                         a.path + ", expected a whole number >= 0");
    b.joint = static_cast<int>(joint);
    b.mass_kg = number(a, "mass_kg");
    const auto c = matrix(a, "com_m", 3, 1);
    const auto J = matrix(a, "inertia_kgm2", 3, 3);
    const auto g = matrix(a, "gravity_mps2", 3, 1);
    for (int i = 0; i < 3; ++i) {
      b.com_m[i] = c[static_cast<std::size_t>(i)];
      b.gravity_mps2[i] = g[static_cast<std::size_t>(i)];
      for (int j = 0; j < 3; ++j) b.inertia_kgm2(i, j) = J[static_cast<std::size_t>(3 * i + j)];
    }
    out.push_back(std::move(b));
  }
  std::stable_sort(out.begin(), out.end(), [](const RigidBodyInfo& x, const RigidBodyInfo& y) {
    return x.joint != y.joint ? x.joint < y.joint : x.name < y.name;
  });
  return out;
}

nlohmann::ordered_json rigid_bodies_json(const std::string& model, const std::vector<RigidBodyInfo>& bodies) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& b : bodies) {
    nlohmann::ordered_json J = nlohmann::ordered_json::array();
    for (int i = 0; i < 3; ++i)
      J.push_back({b.inertia_kgm2(i, 0), b.inertia_kgm2(i, 1), b.inertia_kgm2(i, 2)});
    list.push_back({{"name", b.name},
                    {"joint", b.joint},
                    {"mass_kg", b.mass_kg},
                    {"com_m", {b.com_m.x(), b.com_m.y(), b.com_m.z()}},
                    {"inertia_kgm2", J},
                    {"gravity_mps2", {b.gravity_mps2.x(), b.gravity_mps2.y(), b.gravity_mps2.z()}}});
  }
  return {{"model", model}, {"rigid_bodies", list}};
}

std::string rigid_bodies_text(const std::string& model, const std::vector<RigidBodyInfo>& bodies) {
  std::string s = "model " + model + ": " + std::to_string(bodies.size()) + " rigid bod" +
                  (bodies.size() == 1 ? "y" : "ies") + "\n";
  char line[512];
  for (const auto& b : bodies) {
    std::snprintf(line, sizeof line,
                  "  %-12s joint %d  mass %.6g kg  com (%.6g, %.6g, %.6g) m  inertia diag (%.6g, %.6g, %.6g) "
                  "off (%.3g, %.3g, %.3g) kg m^2\n",
                  b.name.c_str(), b.joint, b.mass_kg, b.com_m.x(), b.com_m.y(), b.com_m.z(), b.inertia_kgm2(0, 0),
                  b.inertia_kgm2(1, 1), b.inertia_kgm2(2, 2), b.inertia_kgm2(0, 1), b.inertia_kgm2(0, 2),
                  b.inertia_kgm2(1, 2));
    s += line;
  }
  return s;
}

}  // namespace bondsim::multibody
