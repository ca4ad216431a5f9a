#include "bondsim/importers/urdf/mesh_uri.h"

#include <stdexcept>

namespace bondsim::importers::urdf {

PackagePath parse_package_option(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument("found --package '" + text + "', expected NAME=PATH");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::vector<std::filesystem::path> split_search_path(const std::string& value) {
  std::vector<std::filesystem::path> out;
  std::size_t start = 0;
  while (start <= value.size()) {
    const auto end = value.find(':', start);
    const std::string entry = value.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!entry.empty()) out.emplace_back(entry);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::filesystem::path resolve_mesh(const std::string& uri, const MeshSearch& search, const SourceLoc& where) {
  std::vector<std::filesystem::path> tried;
  const std::string package_scheme = "package://";
  const std::string file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const auto& p : search.packages) {
      if (p.name == name) tried.push_back(p.folder / inside);
    }
    for (const auto& folder : search.ros_package_path) {
      tried.push_back(folder / name / inside);
      if (folder.filename() == name) tried.push_back(folder / inside);
    }
  } else if (uri.rfind(file_scheme, 0) == 0) {
    tried.emplace_back(uri.substr(file_scheme.size()));
  } else if (uri.find("://") != std::string::npos) {
    throw SourceError(where, "found mesh URI '" + uri + "', expected package://, file:// or a relative path");
  } else {
    const std::filesystem::path p(uri);
    tried.push_back(p.is_absolute() ? p : search.urdf_folder / p);
  }
  for (const auto& path : tried) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) return path;
  }
  std::vector<std::string> notes;
  for (const auto& path : tried) notes.push_back("searched " + path.string());
  if (tried.empty()) {
    notes.push_back("no --package " + uri.substr(package_scheme.size(), uri.find('/', package_scheme.size()) -
                                                                             package_scheme.size()) +
                    "=PATH was given and $ROS_PACKAGE_PATH is empty");
  }
  throw SourceError(where, "mesh '" + uri + "' not found, expected an existing file (give --package NAME=PATH "
                           "or set $ROS_PACKAGE_PATH for package:// URIs)",
                    notes);
}

}  // namespace bondsim::importers::urdf
