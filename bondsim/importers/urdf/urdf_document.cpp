#include "bondsim/importers/urdf/urdf_document.h"

#include <tinyxml2.h>

#include <cctype>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include "bondsim/importers/urdf/rotations.h"

namespace bondsim::importers::urdf {

std::string joint_type_name(JointType type) {
  switch (type) {
    case JointType::revolute: return "revolute";
    case JointType::continuous: return "continuous";
    case JointType::prismatic: return "prismatic";
    case JointType::fixed: return "fixed";
    case JointType::floating: return "floating";
  }
  return "fixed";
}

namespace {

// Finds elements' places: tinyxml2 gives the line; the column is that of "<NAME" on it.
class Locator {
 public:
  Locator(const std::string& text, std::string file) : file_(std::move(file)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }

  SourceLoc at(const tinyxml2::XMLElement& e) const {
    SourceLoc where{file_, e.GetLineNum(), 0};
    const auto row = static_cast<std::size_t>(where.line - 1);
    if (where.line >= 1 && row < lines_.size()) {
      const auto col = lines_[row].find(std::string("<") + e.Name());
      if (col != std::string::npos) where.column = static_cast<int>(col) + 1;
    }
    return where;
  }
  SourceLoc line(int number) const { return {file_, number, 0}; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
};

[[noreturn]] void fail(const SourceLoc& where, const std::string& message) {
  throw SourceError(where, message);
}

std::string describe(const tinyxml2::XMLElement& e) {
  const char* name = e.Attribute("name");
  std::string s = std::string("<") + e.Name();
  if (name != nullptr) s += std::string(" name=\"") + name + "\"";
  return s + ">";
}

// Whitespace-separated decimal numbers, independent of the locale.
std::vector<double> numbers(const Locator& loc, const tinyxml2::XMLElement& e, const char* attribute,
                            const std::string& text) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
    if (i == text.size()) break;
    std::size_t j = i;
    while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j])) == 0) ++j;
    const std::string word = text.substr(i, j - i);
    const char* first = word.c_str();
    if (*first == '+') ++first;  // from_chars takes no leading '+'
    double value = 0.0;
    const auto [end, ec] = std::from_chars(first, word.c_str() + word.size(), value);
    if (ec != std::errc() || end != word.c_str() + word.size()) {
      fail(loc.at(e), "found '" + word + "' in attribute " + attribute + " of " + describe(e) +
                          ", expected a decimal number");
    }
    out.push_back(value);
    i = j;
  }
  return out;
}

std::optional<std::vector<double>> optional_numbers(const Locator& loc, const tinyxml2::XMLElement& e,
                                                    const char* attribute, std::size_t count) {
  const char* text = e.Attribute(attribute);
  if (text == nullptr) return std::nullopt;
  auto values = numbers(loc, e, attribute, text);
  if (values.size() != count) {
    fail(loc.at(e), "found " + std::to_string(values.size()) + " numbers in attribute " + attribute +
                        "=\"" + text + "\" of " + describe(e) + ", expected " + std::to_string(count));
  }
  return values;
}

std::vector<double> required_numbers(const Locator& loc, const tinyxml2::XMLElement& e,
                                     const char* attribute, std::size_t count) {
  auto values = optional_numbers(loc, e, attribute, count);
  if (!values) {
    fail(loc.at(e), "found " + describe(e) + " without attribute " + attribute + ", expected " +
                        attribute + "=\"" + (count == 1 ? "NUMBER" : std::to_string(count) + " numbers") +
                        "\"");
  }
  return *values;
}

double required_number(const Locator& loc, const tinyxml2::XMLElement& e, const char* attribute) {
  return required_numbers(loc, e, attribute, 1)[0];
}

double number_or(const Locator& loc, const tinyxml2::XMLElement& e, const char* attribute, double fallback) {
  auto values = optional_numbers(loc, e, attribute, 1);
  return values ? (*values)[0] : fallback;
}

std::string required_attribute(const Locator& loc, const tinyxml2::XMLElement& e, const char* attribute) {
  const char* text = e.Attribute(attribute);
  if (text == nullptr || *text == '\0') {
    fail(loc.at(e), "found " + describe(e) + " without attribute " + attribute + ", expected " + attribute +
                        "=\"...\"");
  }
  return text;
}

const tinyxml2::XMLElement& required_child(const Locator& loc, const tinyxml2::XMLElement& e,
                                           const char* child) {
  const auto* c = e.FirstChildElement(child);
  if (c == nullptr) fail(loc.at(e), "found " + describe(e) + " without <" + child + ">, expected one");
  return *c;
}

Eigen::Isometry3d read_origin(const Locator& loc, const tinyxml2::XMLElement& parent) {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  const auto* e = parent.FirstChildElement("origin");
  if (e == nullptr) return origin;
  if (auto xyz = optional_numbers(loc, *e, "xyz", 3)) origin.translation() = Eigen::Vector3d((*xyz)[0], (*xyz)[1], (*xyz)[2]);
  if (auto rpy = optional_numbers(loc, *e, "rpy", 3)) origin.linear() = rpy_matrix((*rpy)[0], (*rpy)[1], (*rpy)[2]);
  return origin;
}

std::optional<Eigen::Vector4d> read_colour(const Locator& loc, const tinyxml2::XMLElement& material) {
  const auto* colour = material.FirstChildElement("color");
  if (colour == nullptr) return std::nullopt;
  const auto rgba = required_numbers(loc, *colour, "rgba", 4);
  return Eigen::Vector4d(rgba[0], rgba[1], rgba[2], rgba[3]);
}

Geometry read_geometry(const Locator& loc, const tinyxml2::XMLElement& shape) {
  const auto& g = required_child(loc, shape, "geometry");
  const auto* e = g.FirstChildElement();
  if (e == nullptr) fail(loc.at(g), "found an empty <geometry>, expected <mesh>, <box>, <cylinder> or <sphere>");
  Geometry out;
  out.where = loc.at(*e);
  const std::string kind = e->Name();
  auto positive = [&](double v, const char* what) {
    if (!(v > 0.0)) {
      fail(out.where, "found " + std::string(what) + " " + std::to_string(v) + " in <" + kind +
                          ">, expected a positive size");
    }
  };
  if (kind == "mesh") {
    out.kind = Geometry::Kind::mesh;
    out.filename = required_attribute(loc, *e, "filename");
    if (auto s = optional_numbers(loc, *e, "scale", 3)) out.scale = Eigen::Vector3d((*s)[0], (*s)[1], (*s)[2]);
    for (int i = 0; i < 3; ++i) {
      if (out.scale[i] == 0.0) fail(out.where, "found a zero scale in <mesh>, expected non-zero factors");
    }
  } else if (kind == "box") {
    out.kind = Geometry::Kind::box;
    const auto s = required_numbers(loc, *e, "size", 3);
    out.size = Eigen::Vector3d(s[0], s[1], s[2]);
    for (int i = 0; i < 3; ++i) positive(out.size[i], "size");
  } else if (kind == "cylinder") {
    out.kind = Geometry::Kind::cylinder;
    out.radius = required_number(loc, *e, "radius");
    out.length = required_number(loc, *e, "length");
    positive(out.radius, "radius");
    positive(out.length, "length");
  } else if (kind == "sphere") {
    out.kind = Geometry::Kind::sphere;
    out.radius = required_number(loc, *e, "radius");
    positive(out.radius, "radius");
  } else {
    fail(out.where, "found <" + kind + "> in <geometry>, expected <mesh>, <box>, <cylinder> or <sphere>");
  }
  return out;
}

Inertial read_inertial(const Locator& loc, const tinyxml2::XMLElement& e) {
  Inertial in;
  in.where = loc.at(e);
  in.origin = read_origin(loc, e);
  in.mass = required_number(loc, required_child(loc, e, "mass"), "value");
  if (!(in.mass >= 0.0)) {
    fail(loc.at(required_child(loc, e, "mass")), "found mass " + std::to_string(in.mass) +
                                                    " in <inertial>, expected a mass >= 0 kg");
  }
  const auto& i = required_child(loc, e, "inertia");
  const double ixx = required_number(loc, i, "ixx"), ixy = required_number(loc, i, "ixy"),
               ixz = required_number(loc, i, "ixz"), iyy = required_number(loc, i, "iyy"),
               iyz = required_number(loc, i, "iyz"), izz = required_number(loc, i, "izz");
  in.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return in;
}

Shape read_shape(const Locator& loc, const tinyxml2::XMLElement& e,
                 const std::map<std::string, Eigen::Vector4d>& materials) {
  Shape s;
  s.where = loc.at(e);
  s.origin = read_origin(loc, e);
  s.geometry = read_geometry(loc, e);
  if (const auto* m = e.FirstChildElement("material")) {
    s.rgba = read_colour(loc, *m);
    if (!s.rgba) {
      const char* name = m->Attribute("name");
      if (name != nullptr) {
        auto it = materials.find(name);
        if (it != materials.end()) s.rgba = it->second;
      }
    }
  }
  return s;
}

JointType read_joint_type(const Locator& loc, const tinyxml2::XMLElement& e) {
  const std::string type = required_attribute(loc, e, "type");
  if (type == "revolute") return JointType::revolute;
  if (type == "continuous") return JointType::continuous;
  if (type == "prismatic") return JointType::prismatic;
  if (type == "fixed") return JointType::fixed;
  if (type == "floating") return JointType::floating;
  if (type == "planar") {
    fail(loc.at(e), "found joint type 'planar' in " + describe(e) +
                        ", expected revolute, continuous, prismatic, fixed or floating (a planar joint is not "
                        "imported)");
  }
  fail(loc.at(e), "unknown joint type '" + type + "' in " + describe(e) +
                      ", expected revolute, continuous, prismatic, fixed or floating");
}

Joint read_joint(const Locator& loc, const tinyxml2::XMLElement& e) {
  Joint j;
  j.where = loc.at(e);
  j.name = required_attribute(loc, e, "name");
  j.type = read_joint_type(loc, e);
  j.parent = required_attribute(loc, required_child(loc, e, "parent"), "link");
  j.child = required_attribute(loc, required_child(loc, e, "child"), "link");
  j.origin = read_origin(loc, e);
  if (const auto* a = e.FirstChildElement("axis")) {
    const auto xyz = required_numbers(loc, *a, "xyz", 3);
    j.axis = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    const bool moves = j.type == JointType::revolute || j.type == JointType::continuous ||
                       j.type == JointType::prismatic;
    if (moves && !(j.axis.norm() > 1e-12)) {
      fail(loc.at(*a), "found axis xyz=\"0 0 0\" in " + describe(e) + ", expected a non-zero axis");
    }
  }
  if (const auto* l = e.FirstChildElement("limit")) {
    Limit limit;
    limit.lower = number_or(loc, *l, "lower", 0.0);
    limit.upper = number_or(loc, *l, "upper", 0.0);
    limit.effort = number_or(loc, *l, "effort", 0.0);
    limit.velocity = number_or(loc, *l, "velocity", 0.0);
    j.limit = limit;
  }
  if ((j.type == JointType::revolute || j.type == JointType::prismatic) && !j.limit) {
    fail(j.where, "found " + joint_type_name(j.type) + " " + describe(e) +
                      " without <limit>, expected <limit lower upper effort velocity/> (the URDF requires it)");
  }
  if (const auto* d = e.FirstChildElement("dynamics")) {
    j.damping = number_or(loc, *d, "damping", 0.0);
    j.friction = number_or(loc, *d, "friction", 0.0);
    if (j.damping < 0.0 || j.friction < 0.0) {
      fail(loc.at(*d), "found a negative damping or friction in " + describe(e) + ", expected values >= 0");
    }
  }
  if (const auto* m = e.FirstChildElement("mimic")) {
    Mimic mimic;
    mimic.where = loc.at(*m);
    mimic.joint = required_attribute(loc, *m, "joint");
    mimic.multiplier = number_or(loc, *m, "multiplier", 1.0);
    mimic.offset = number_or(loc, *m, "offset", 0.0);
    j.mimic = mimic;
  }
  return j;
}

Document read_xml(const std::string& text, const std::filesystem::path& file) {
  const Locator loc(text, file.string());
  tinyxml2::XMLDocument xml;
  if (xml.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::string reason = xml.ErrorStr() != nullptr ? xml.ErrorStr() : "unknown";
    // tinyxml2 prefixes its own "Error=... ErrorID=... Line=N"; keep what follows.
    if (auto at = reason.find(": "); reason.rfind("Error=", 0) == 0 && at != std::string::npos) {
      reason = reason.substr(at + 2);
    }
    fail(loc.line(xml.ErrorLineNum()), "malformed XML (" + std::string(xml.ErrorName()) + ": " + reason +
                                           "), expected a well-formed URDF document");
  }
  const auto* robot = xml.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    fail(robot != nullptr ? loc.at(*robot) : loc.line(1),
         std::string("found <") + (robot != nullptr ? robot->Name() : "") + "> as the document's root, expected <robot>");
  }
  Document doc;
  doc.file = file;
  doc.where = loc.at(*robot);
  doc.robot_name = required_attribute(loc, *robot, "name");

  std::map<std::string, Eigen::Vector4d> materials;
  for (const auto* m = robot->FirstChildElement("material"); m != nullptr; m = m->NextSiblingElement("material")) {
    const char* name = m->Attribute("name");
    auto rgba = read_colour(loc, *m);
    if (name != nullptr && rgba) materials[name] = *rgba;
  }
  std::map<std::string, SourceLoc> seen_links, seen_joints;
  for (const auto* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    Link link;
    link.where = loc.at(*e);
    link.name = required_attribute(loc, *e, "name");
    if (auto [it, fresh] = seen_links.emplace(link.name, link.where); !fresh) {
      throw SourceError(link.where, "found a second link named '" + link.name + "', expected unique link names",
                        {"the first is at " + format_line_column(it->second)});
    }
    if (const auto* in = e->FirstChildElement("inertial")) link.inertial = read_inertial(loc, *in);
    for (const auto* v = e->FirstChildElement("visual"); v != nullptr; v = v->NextSiblingElement("visual")) {
      link.visuals.push_back(read_shape(loc, *v, materials));
    }
    for (const auto* c = e->FirstChildElement("collision"); c != nullptr; c = c->NextSiblingElement("collision")) {
      link.collisions.push_back(read_shape(loc, *c, materials));
    }
    doc.links.push_back(std::move(link));
  }
  for (const auto* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint")) {
    Joint joint = read_joint(loc, *e);
    if (auto [it, fresh] = seen_joints.emplace(joint.name, joint.where); !fresh) {
      throw SourceError(joint.where, "found a second joint named '" + joint.name + "', expected unique joint names",
                        {"the first is at " + format_line_column(it->second)});
    }
    doc.joints.push_back(std::move(joint));
  }
  if (doc.links.empty()) fail(doc.where, "found a <robot> without <link>, expected at least one link");
  return doc;
}

}  // namespace

Document read_document_text(const std::string& text, const std::filesystem::path& file) {
  return read_xml(text, file);
}

Document read_document(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw SourceError({file.string(), 0, 0}, "cannot open the file, expected a readable URDF file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_xml(text.str(), file);
}

}  // namespace bondsim::importers::urdf
