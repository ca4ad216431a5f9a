#include "visual/script/load_script.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "visual/script/parser.h"

namespace bondsim::visual {

Scene load_scene(const std::filesystem::path& script_file, const BuildOptions& options) {
  const std::string name = script_file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(script_file, ec))
    throw SourceError({name, 0, 0}, "a folder, expected a scene script file");
  std::ifstream in(script_file, std::ios::binary);
  if (!in)
    throw SourceError({name, 0, 0}, std::string("cannot open the file (") + std::strerror(errno) +
                                        "), expected a readable scene script");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SourceError({name, 0, 0}, "read failure, expected a readable scene script");
  return build_scene(parse_script_text(text.str(), name), options);
}

}  // namespace bondsim::visual
