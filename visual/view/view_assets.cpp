#include "visual/view/view_assets.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "layout/install_layout.h"

namespace bondsim::visual {

namespace fs = std::filesystem;

namespace {

bool has_page(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "index.html", ec);
}

bool segment_ok(std::string_view s) {
  if (s.empty() || s.front() == '.') return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
          c == '-'))
      return false;
  return true;
}

}  // namespace

fs::path find_view_assets() {
  std::string looked;
  if (const char* env = std::getenv("BONDSIM_VIEWER_DIR"); env && *env) {
    if (has_page(env)) return env;
    throw std::runtime_error(std::string("$BONDSIM_VIEWER_DIR is '") + env +
                             "', expected a folder holding the viewer's index.html");
  }
  if (const auto bin = layout::program_dir()) {
    if (has_page(*bin / "viewer")) return *bin / "viewer";
    looked += (*bin / "viewer").string();
  }
  if (const auto data = layout::installed_data_dir()) {
    if (has_page(*data / "viewer")) return *data / "viewer";
    looked += ", " + (*data / "viewer").string();
  }
  throw std::runtime_error("cannot find the browser viewer's page: looked at " + (looked.empty() ? "nothing" : looked) +
                           ", expected index.html there (built with the program; or set $BONDSIM_VIEWER_DIR)");
}

std::optional<fs::path> asset_file(const fs::path& root, std::string_view path) {
  if (path == "/") path = "/index.html";
  if (path.empty() || path.front() != '/') return std::nullopt;
  fs::path file = root;
  std::string_view rest = path.substr(1);
  while (true) {
    const std::size_t slash = rest.find('/');
    const std::string_view segment = rest.substr(0, slash);
    if (!segment_ok(segment)) return std::nullopt;
    file /= std::string(segment);
    if (slash == std::string_view::npos) break;
    rest = rest.substr(slash + 1);
  }
  const std::string ext = file.extension().string();
  if (ext != ".html" && ext != ".js" && ext != ".css" && ext != ".png" && ext != ".json") return std::nullopt;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::string content_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".json") return "application/json";
  return "application/octet-stream";
}

}  // namespace bondsim::visual
