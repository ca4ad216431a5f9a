#pragma once
// Where an installed bondsim keeps its data.  `cmake --install` (and the .deb) put both
// programs in <prefix>/bin and their data in <prefix>/share/bondsim:
//   models/lib     the model library (`import multibody;`)
//   models/parts   the project's part meshes (`Part NAME`, mesh_volume("NAME"))
//   models, scripts   the paper's models and scene scripts
// The data folder is found from the running executable (/proc/self/exe), never from a
// path compiled in, so an installation works wherever its prefix is unpacked and needs
// neither the source nor the build tree.  A program run from the build tree has no data
// folder; it finds a clone's models by walking up from the model or script file.

#include <filesystem>
#include <optional>

namespace bondsim::layout {

// The folder holding the running program's executable; nullopt when /proc/self/exe
// cannot be read.
std::optional<std::filesystem::path> program_dir();

// The data folder of an installation whose programs are in `bin_dir`, when there is one
// (it holds models/); else nullopt.
std::optional<std::filesystem::path> data_dir_beside(const std::filesystem::path& bin_dir);

// The running program's data folder, and its model library and parts folders (each
// nullopt when the program is not an installed one, or the folder is missing).
std::optional<std::filesystem::path> installed_data_dir();
std::optional<std::filesystem::path> installed_library_dir();
std::optional<std::filesystem::path> installed_parts_dir();

}  // namespace bondsim::layout
