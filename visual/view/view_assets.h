#pragma once
// Where the page's files are, and which of them a request may name.  The build puts the
// page (visual/view/page/) and the three.js files it uses (installed by `npm ci` from the
// pinned package-lock.json) in `viewer/` beside the bondsim-visual executable; an
// installation has them in share/bondsim/viewer/.  $BONDSIM_VIEWER_DIR overrides both.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace bondsim::visual {

// The asset folder (it holds index.html); throws std::runtime_error naming the places
// looked at when there is none.
std::filesystem::path find_view_assets();

// The file a request target's path names inside `root`, or nullopt: "/" is index.html;
// otherwise each segment of letters, digits, '.', '_' and '-' not starting with '.',
// an extension the page uses (html, js, css, png, json), and an existing regular file.
std::optional<std::filesystem::path> asset_file(const std::filesystem::path& root, std::string_view path);

// "text/javascript; charset=utf-8" and so on, by extension.
std::string content_type(const std::filesystem::path& file);

}  // namespace bondsim::visual
