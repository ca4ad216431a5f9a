#pragma once
// The paper's three scripts as committed in scripts/, for tests.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bondsim::testing {

inline std::filesystem::path source_dir() { return BONDSIM_SOURCE_DIR; }

inline std::filesystem::path paper_script(const std::string& name) {
  return source_dir() / "scripts" / name;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bondsim::testing
