#pragma once
// Where `Part NAME` looks for its mesh file.  The folders, in this order (the first
// folder holding a match wins):
//   1. the script's folder;
//   2. <script folder>/parts;
//   3. <project>/models/parts, where <project> is the nearest folder, starting at the
//      script's folder and walking up, that has a models/parts folder (so a script in
//      a clone's scripts/ finds the parts the project ships);
//   4. each --parts DIR, in the order given;
//   5. each folder of the BONDSIM_PARTS environment variable (colon-separated);
//   6. the installed parts (<prefix>/share/bondsim/models/parts, found from the
//      running program; layout/).
// A folder that appears twice is searched once, at its first place.  In a folder the
// candidates are, in order: NAME.stl (any letter case of "stl"), then NAME.EXT for any
// other extension assimp reads (alphabetically), then NAME itself if it already ends in
// such an extension.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::visual {

struct PartSearchPath {
  std::vector<std::filesystem::path> folders;
};

// `env_parts` is the value of BONDSIM_PARTS (empty or unset: nothing).
PartSearchPath make_part_search_path(const std::filesystem::path& script_file,
                                     const std::vector<std::filesystem::path>& extra_dirs,
                                     const std::string& env_parts);

// Same, reading BONDSIM_PARTS from the environment.
PartSearchPath make_part_search_path(const std::filesystem::path& script_file,
                                     const std::vector<std::filesystem::path>& extra_dirs);

// The file for part `name`, or nullopt if no folder holds one.
std::optional<std::filesystem::path> find_part(const PartSearchPath& path, const std::string& name);

// Whether assimp reads files with this extension ("obj", no dot, any case).
bool mesh_extension_supported(const std::string& extension);

}  // namespace bondsim::visual
