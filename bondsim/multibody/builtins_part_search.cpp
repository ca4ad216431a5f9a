#include "bondsim/multibody/builtins_part_search.h"

#include <algorithm>
#include <system_error>

#include "layout/install_layout.h"

namespace bondsim::multibody {

namespace fs = std::filesystem;

namespace {

void add_folder(std::vector<fs::path>& out, const fs::path& folder) {
  std::error_code ec;
  fs::path norm = fs::weakly_canonical(folder, ec);
  if (ec) norm = folder.lexically_normal();
  if (std::find(out.begin(), out.end(), norm) == out.end()) out.push_back(norm);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::vector<fs::path> model_part_folders(const fs::path& model_file,
                                         const std::vector<fs::path>& library_path,
                                         const std::string& env_parts) {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::path dir = fs::absolute(model_file, ec).parent_path();
  if (ec) dir = model_file.parent_path();
  add_folder(out, dir);
  add_folder(out, dir / "parts");
  for (fs::path up = dir; !up.empty(); up = up.parent_path()) {
    if (fs::is_directory(up / "models" / "parts", ec)) {
      add_folder(out, up / "models" / "parts");
      break;
    }
    if (up == up.parent_path()) break;
  }
  for (const auto& lib : library_path) {
    add_folder(out, lib);
    add_folder(out, lib / "parts");
  }
  std::size_t start = 0;
  while (start <= env_parts.size() && !env_parts.empty()) {
    const std::size_t colon = env_parts.find(':', start);
    const std::string item = env_parts.substr(start, colon == std::string::npos ? std::string::npos
                                                                                 : colon - start);
    if (!item.empty()) add_folder(out, item);
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (const auto installed = layout::installed_parts_dir()) add_folder(out, *installed);
  return out;
}

std::optional<fs::path> find_model_part(const std::vector<fs::path>& folders, const std::string& name) {
  // ".stl" in each of its eight letter cases, then the other formats.
  std::vector<std::string> extensions;
  for (int mask = 0; mask < 8; ++mask) {
    std::string ext = ".stl";
    for (int k = 0; k < 3; ++k)
      if (mask & (1 << k)) ext[static_cast<std::size_t>(k + 1)] = static_cast<char>(ext[static_cast<std::size_t>(k + 1)] - 'a' + 'A');
    extensions.push_back(ext);
  }
  for (const char* ext : {".obj", ".ply", ".off"}) extensions.emplace_back(ext);
  for (const auto& folder : folders) {
    for (const auto& ext : extensions) {
      const fs::path candidate = folder / (name + ext);
      if (is_file(candidate)) return candidate;
    }
    if (is_file(folder / name)) return folder / name;
  }
  return std::nullopt;
}

}  // namespace bondsim::multibody
