#include "layout/install_layout.h"

#include <system_error>

namespace bondsim::layout {

namespace fs = std::filesystem;

namespace {

std::optional<fs::path> existing_dir(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) return p;
  return std::nullopt;
}

std::optional<fs::path> below_data_dir(const char* relative) {
  const auto data = installed_data_dir();
  return data ? existing_dir(*data / relative) : std::nullopt;
}

}  // namespace

std::optional<fs::path> program_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec || self.empty()) return std::nullopt;
  return self.parent_path();
}

std::optional<fs::path> data_dir_beside(const fs::path& bin_dir) {
  const fs::path data = (bin_dir / BONDSIM_DATA_FROM_BINDIR).lexically_normal();
  if (!existing_dir(data / "models")) return std::nullopt;
  return data;
}

std::optional<fs::path> installed_data_dir() {
  // The executable does not move while it runs: look once.
  static const std::optional<fs::path> data = [] {
    const auto bin = program_dir();
    return bin ? data_dir_beside(*bin) : std::nullopt;
  }();
  return data;
}

std::optional<fs::path> installed_library_dir() { return below_data_dir("models/lib"); }

std::optional<fs::path> installed_parts_dir() { return below_data_dir("models/parts"); }

}  // namespace bondsim::layout
