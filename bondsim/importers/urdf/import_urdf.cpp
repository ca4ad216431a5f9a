#include "bondsim/importers/urdf/import_urdf.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "bondsim/importers/urdf/kinematic_tree.h"
#include "bondsim/importers/urdf/model_text.h"
#include "bondsim/importers/urdf/names.h"
#include "bondsim/importers/urdf/scene_text.h"
#include "geometry/meshfile/write_stl.h"

namespace bondsim::importers::urdf {

namespace {

// Written beside its destination and renamed into place: a reader never sees half a file.
void write_text(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(temporary.string() + ": cannot be written");
  }
  std::filesystem::rename(temporary, path);
}

// The header row of a CSV input: its column names, with their columns for messages.
std::vector<std::pair<std::string, int>> csv_header(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SourceError({file.string(), 0, 0}, "cannot open the file, expected a readable CSV file");
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  std::vector<std::pair<std::string, int>> names;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    std::string name = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = name.find_first_not_of(" \t\r");
    const auto last = name.find_last_not_of(" \t\r");
    names.emplace_back(first == std::string::npos ? "" : name.substr(first, last - first + 1),
                       static_cast<int>(start) + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

// Checks a CSV input's header against the joints: t_s and, per independent joint, the
// column `column(joint)`; every joint's column is needed when `all`.  Returns the joint
// indices that have one.
std::vector<int> check_columns(const std::filesystem::path& file, const Tree& tree,
                               std::string (*column)(const MovableJoint&), bool all, const std::string& what) {
  const auto header = csv_header(file);
  std::vector<int> found;
  bool time = false;
  std::string expected = "t_s";
  for (std::size_t k : tree.independent()) expected += ", " + column(tree.joints[k]);
  for (const auto& [name, col] : header) {
    const SourceLoc where{file.string(), 1, col};
    if (name == "t_s") {
      time = true;
      continue;
    }
    bool known = false;
    for (std::size_t k : tree.independent()) {
      if (column(tree.joints[k]) == name) {
        found.push_back(tree.joints[k].index);
        known = true;
      }
    }
    if (!known) {
      throw SourceError(where, "found column '" + name + "' in the " + what + " file, expected " + expected +
                                   " (a header row naming the columns)");
    }
  }
  if (!time) {
    throw SourceError({file.string(), 1, 1}, "found no column t_s in the " + what + " file, expected " + expected);
  }
  if (all) {
    for (std::size_t k : tree.independent()) {
      const MovableJoint& j = tree.joints[k];
      if (std::find(found.begin(), found.end(), j.index) == found.end()) {
        throw SourceError({file.string(), 1, 1}, "found no column " + column(j) + " (joint '" + j.name +
                                                     "') in the " + what + " file, expected " + expected);
      }
    }
  }
  return found;
}

}  // namespace

ImportResult import_urdf(const ImportOptions& options) {
  Tree tree = build_tree(read_document(options.urdf));
  const std::string name = identifier(options.name.empty() ? tree.document.robot_name : options.name);
  MeshSearch search{options.urdf.parent_path().empty() ? std::filesystem::path(".") : options.urdf.parent_path(),
                    options.packages, options.ros_package_path};
  const std::string source = options.urdf.filename().string();
  const Scene scene = scene_text(tree, name, search, source);
  const ModelNames names = model_names(tree, name);
  TableInputs tables;
  if (!options.efforts.empty()) {
    tables.effort_columns = check_columns(options.efforts, tree, effort_column, false, "efforts");
    tables.efforts = name + "_efforts.csv";
  }
  if (!options.drive.empty()) {
    check_columns(options.drive, tree, position_column, true, "drive");
    tables.drive = name + "_drive.csv";
  }
  const std::string model = model_text(tree, names, scene.pose_joints, scene.probes, source, tables);

  std::filesystem::create_directories(options.out);
  if (!scene.parts.empty()) std::filesystem::create_directories(options.out / "parts");
  for (const auto& part : scene.parts) {
    geometry::write_binary_stl(options.out / "parts" / (part.name + ".stl"), part.soup, part.name);
  }
  ImportResult result;
  result.name = name;
  result.model = options.out / (name + ".bgm");
  result.scene = options.out / (name + ".scn");
  write_text(result.scene, scene.text);
  if (!options.efforts.empty()) {
    std::filesystem::copy_file(options.efforts, options.out / tables.efforts,
                               std::filesystem::copy_options::overwrite_existing);
  }
  if (!options.drive.empty()) {
    std::filesystem::copy_file(options.drive, options.out / tables.drive,
                               std::filesystem::copy_options::overwrite_existing);
  }
  write_text(result.model, model);
  for (const auto& j : tree.joints) {
    if (j.type != JointType::floating) (j.leader ? result.mimic_joints : result.independent_joints)++;
  }
  result.floating_base = tree.floating_base;
  result.bodies = tree.bodies.size();
  result.parts = scene.parts.size();
  return result;
}

}  // namespace bondsim::importers::urdf
