#include "bondsim/importers/urdf/import_urdf.h"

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

}  // namespace

ImportResult import_urdf(const ImportOptions& options) {
  Tree tree = build_tree(read_document(options.urdf));
  const std::string name = identifier(options.name.empty() ? tree.document.robot_name : options.name);
  MeshSearch search{options.urdf.parent_path().empty() ? std::filesystem::path(".") : options.urdf.parent_path(),
                    options.packages, options.ros_package_path};
  const std::string source = options.urdf.filename().string();
  const Scene scene = scene_text(tree, name, search, source);
  const ModelNames names = model_names(tree, name);
  const std::string model = model_text(tree, names, scene.chain, scene.probes, source);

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
  write_text(result.model, model);
  for (const auto& j : tree.joints) (j.leader ? result.mimic_joints : result.independent_joints)++;
  result.bodies = tree.bodies.size();
  result.parts = scene.parts.size();
  return result;
}

}  // namespace bondsim::importers::urdf
