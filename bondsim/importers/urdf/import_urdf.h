#pragma once
// `bondsim import urdf`: a URDF file -> DIR/NAME.bgm (the model), DIR/NAME.scn (the scene
// script) and DIR/parts/*.stl (its meshes).  Everything is read, checked and generated
// in memory first; files are written only when all of it succeeded, so a failed import
// writes nothing.

#include <filesystem>
#include <string>
#include <vector>

#include "bondsim/importers/urdf/mesh_uri.h"

namespace bondsim::importers::urdf {

struct ImportOptions {
  std::filesystem::path urdf;
  std::filesystem::path out;
  std::vector<PackagePath> packages;
  std::vector<std::filesystem::path> ros_package_path;
  std::string name;  // empty: the URDF's robot name
};

struct ImportResult {
  std::string name;
  std::filesystem::path model;
  std::filesystem::path scene;
  std::size_t independent_joints = 0;
  std::size_t mimic_joints = 0;
  std::size_t bodies = 0;
  std::size_t parts = 0;
};

// Throws SourceError (the URDF's problems, at their element) or std::runtime_error (a
// file that cannot be written).
ImportResult import_urdf(const ImportOptions& options);

}  // namespace bondsim::importers::urdf
