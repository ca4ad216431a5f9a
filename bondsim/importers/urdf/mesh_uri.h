#pragma once
// Where a URDF mesh URI points on disk.
//   package://NAME/REST  each --package NAME=PATH given for NAME (PATH/REST), then each
//                        folder F of $ROS_PACKAGE_PATH (F/NAME/REST, and F/REST when F
//                        itself is the package NAME), in order;
//   file:///ABS          that path;
//   REL (no scheme)      the URDF file's folder / REL.
// The first existing file wins.  A URI found nowhere is a SourceError at the <mesh>
// element listing every path tried.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "diagnostics/source_error.h"

namespace bondsim::importers::urdf {

struct PackagePath {
  std::string name;
  std::filesystem::path folder;
};

struct MeshSearch {
  std::filesystem::path urdf_folder;
  std::vector<PackagePath> packages;      // --package, in order
  std::vector<std::filesystem::path> ros_package_path;  // $ROS_PACKAGE_PATH, in order
};

// "NAME=PATH" -> {NAME, PATH}; throws std::invalid_argument naming the text otherwise.
PackagePath parse_package_option(const std::string& text);

// The folders of a colon-separated $ROS_PACKAGE_PATH (empty entries skipped).
std::vector<std::filesystem::path> split_search_path(const std::string& value);

std::filesystem::path resolve_mesh(const std::string& uri, const MeshSearch& search, const SourceLoc& where);

}  // namespace bondsim::importers::urdf
