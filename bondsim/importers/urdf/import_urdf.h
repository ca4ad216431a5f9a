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
  // CSV inputs (model_text.h, TableInputs), copied beside the model as NAME_efforts.csv
  // and NAME_drive.csv: efforts has t_s and tau<i>_Nm (tau<i>_N) columns, drive has t_s
  // and q<i>_rad (q<i>_m) for every independent joint.
  std::filesystem::path efforts;
  std::filesystem::path drive;
};

struct ImportResult {
  std::string name;
  std::filesystem::path model;
  std::filesystem::path scene;
  std::size_t independent_joints = 0;
  std::size_t mimic_joints = 0;
  bool floating_base = false;
  std::size_t bodies = 0;
  std::size_t parts = 0;
};

// Throws SourceError (the URDF's problems, at their element; a CSV input's header at its
// column) or std::runtime_error (a file that cannot be written).
ImportResult import_urdf(const ImportOptions& options);

}  // namespace bondsim::importers::urdf
