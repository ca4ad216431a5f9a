#include "visual/mesh/part_search.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cstdlib>
#include <system_error>

#include "layout/install_layout.h"

namespace bondsim::visual {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (auto& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}
bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The comparable form of a folder, so "a/../b" and "b" count once.
fs::path normal_form(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  fs::path canon = fs::weakly_canonical(abs, ec);
  return ec ? abs.lexically_normal() : canon;
}

void add_folder(PartSearchPath& path, const fs::path& folder) {
  const fs::path n = normal_form(folder);
  for (const auto& f : path.folders)
    if (normal_form(f) == n) return;
  path.folders.push_back(folder);
}

}  // namespace

bool mesh_extension_supported(const std::string& extension) {
  if (extension.empty()) return false;
  // The importer's format list is fixed for the library build; ask it once.
  static const Assimp::Importer importer;
  return importer.IsExtensionSupported("." + lower(extension));
}

PartSearchPath make_part_search_path(const fs::path& script_file,
                                     const std::vector<fs::path>& extra_dirs,
                                     const std::string& env_parts) {
  PartSearchPath path;
  fs::path folder = script_file.parent_path();
  if (folder.empty()) folder = ".";
  add_folder(path, folder);
  add_folder(path, folder / "parts");
  for (fs::path up = normal_form(folder);; up = up.parent_path()) {
    if (is_dir(up / "models" / "parts")) {
      add_folder(path, up / "models" / "parts");
      break;
    }
    if (up == up.parent_path()) break;
  }
  for (const auto& d : extra_dirs) add_folder(path, d);
  std::size_t from = 0;
  while (from <= env_parts.size()) {
    const std::size_t colon = std::min(env_parts.find(':', from), env_parts.size());
    if (colon > from) add_folder(path, env_parts.substr(from, colon - from));
    from = colon + 1;
  }
  if (const auto installed = layout::installed_parts_dir()) add_folder(path, *installed);
  return path;
}

PartSearchPath make_part_search_path(const fs::path& script_file,
                                     const std::vector<fs::path>& extra_dirs) {
  const char* env = std::getenv("BONDSIM_PARTS");
  return make_part_search_path(script_file, extra_dirs, env ? env : "");
}

std::optional<fs::path> find_part(const PartSearchPath& path, const std::string& name) {
  for (const auto& folder : path.folders) {
    if (!is_dir(folder)) continue;
    std::optional<fs::path> stl;
    std::vector<fs::path> others;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      if (file.size() <= name.size() + 1 || file.compare(0, name.size(), name) != 0 ||
          file[name.size()] != '.')
        continue;
      const std::string ext = file.substr(name.size() + 1);
      if (ext.find('.') != std::string::npos || !is_file(it->path())) continue;
      if (lower(ext) == "stl") {
        if (!stl || file < stl->filename().string()) stl = it->path();
      } else if (mesh_extension_supported(ext)) {
        others.push_back(it->path());
      }
    }
    if (stl) return stl;
    if (!others.empty()) return *std::min_element(others.begin(), others.end());
    const fs::path exact = folder / name;
    if (is_file(exact) && mesh_extension_supported(exact.extension().string().substr(
                              exact.has_extension() ? 1 : 0)))
      return exact;
  }
  return std::nullopt;
}

}  // namespace bondsim::visual
