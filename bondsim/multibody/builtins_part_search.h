#pragma once
// Where a model's mesh builtins (mesh_volume("NAME"), ...) look for part NAME.  The
// same order as the scene scripts' `Part NAME` (docs/scene-language.md), so a model and
// its visual script find the same files:
//   1. the model file's folder;
//   2. <model folder>/parts;
//   3. <project>/models/parts, <project> being the nearest folder, from the model's
//      folder upwards, that has a models/parts folder (a clone's models/abb_irb1600.bgm
//      finds the shipped models/parts/*.stl);
//   4. each library folder (--lib DIR), then DIR/parts;
//   5. each folder of $BONDSIM_PARTS (colon-separated);
//   6. the installed parts (<prefix>/share/bondsim/models/parts, found from the
//      running program; layout/).
// In a folder: NAME.stl (any case of "stl"), then NAME.obj, NAME.ply, NAME.off, then
// NAME itself when it names a file (a name given with its extension).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::multibody {

std::vector<std::filesystem::path> model_part_folders(
    const std::filesystem::path& model_file, const std::vector<std::filesystem::path>& library_path,
    const std::string& env_parts);

std::optional<std::filesystem::path> find_model_part(const std::vector<std::filesystem::path>& folders,
                                                     const std::string& name);

}  // namespace bondsim::multibody
