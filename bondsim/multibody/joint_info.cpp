#include "bondsim/multibody/joint_info.h"

#include <algorithm>
#include <cstdio>
#include <variant>

#include "diagnostics/source_error.h"

namespace bondsim::multibody {

namespace {

const dae::Annotation::Value& field(const dae::Annotation& a, const std::string& name) {
  const auto it = a.fields.find(name);
  if (it == a.fields.end())
    throw SourceError(a.where, "found a joint annotation of " + a.path + " without field " + name +
                                   ", expected index, name, type, axis, mimic_of, multiplier, offset, damping "
                                   "and friction");
  return it->second;
}

double number(const dae::Annotation& a, const std::string& name) {
  if (const double* d = std::get_if<double>(&field(a, name))) return *d;
  throw SourceError(a.where, "found field " + name + " of a joint annotation not a number, expected a number");
}

std::string text(const dae::Annotation& a, const std::string& name) {
  if (const auto* s = std::get_if<std::string>(&field(a, name))) return *s;
  throw SourceError(a.where, "found field " + name + " of a joint annotation not a string, expected a string");
}

}  // namespace

nlohmann::ordered_json joints_json(const dae::System& sys) {
  std::vector<std::pair<double, nlohmann::ordered_json>> rows;
  for (const auto& a : sys.annotations) {
    if (a.kind != "joint") continue;
    nlohmann::ordered_json j;
    const double index = number(a, "index");
    j["index"] = static_cast<int>(index);
    j["name"] = text(a, "name");
    j["type"] = text(a, "type");
    const auto* axis = std::get_if<dae::Annotation::Matrix>(&field(a, "axis"));
    if (axis == nullptr || axis->values.size() != 3)
      throw SourceError(a.where, "found field axis of a joint annotation not a 3-vector, expected a 3-vector");
    j["axis"] = axis->values;
    j["damping"] = number(a, "damping");
    j["friction"] = number(a, "friction");
    if (a.fields.count("lower")) {
      j["limit"] = {{"lower", number(a, "lower")}, {"upper", number(a, "upper")},
                    {"effort", number(a, "effort")}, {"velocity", number(a, "velocity")}};
    }
    if (number(a, "mimic_of") > 0) {
      j["mimic_of"] = static_cast<int>(number(a, "mimic_of"));
      j["multiplier"] = number(a, "multiplier");
      j["offset"] = number(a, "offset");
    }
    rows.emplace_back(index, std::move(j));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (auto& r : rows) out.push_back(std::move(r.second));
  return out;
}

std::string joints_text(const nlohmann::ordered_json& joints) {
  std::string s = std::to_string(joints.size()) + " joint" + (joints.size() == 1 ? "" : "s") + "\n";
  char line[512];
  for (const auto& j : joints) {
    std::snprintf(line, sizeof line, "  %d  %-24s %-10s axis (%.6g, %.6g, %.6g)", j["index"].get<int>(),
                  j["name"].get<std::string>().c_str(), j["type"].get<std::string>().c_str(),
                  j["axis"][0].get<double>(), j["axis"][1].get<double>(), j["axis"][2].get<double>());
    s += line;
    if (j.contains("mimic_of")) {
      std::snprintf(line, sizeof line, "  mimics %d (x %.6g %+.6g)", j["mimic_of"].get<int>(),
                    j["multiplier"].get<double>(), j["offset"].get<double>());
      s += line;
    }
    s += "\n";
  }
  return s;
}

}  // namespace bondsim::multibody
