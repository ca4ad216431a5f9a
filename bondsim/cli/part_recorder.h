#pragma once
// While alive, the multibody library's part builtins (mesh_volume, mesh_com,
// mesh_inertia: a part named by their first argument) also record the mesh file each
// call finds, so `bondsim export fmu` knows which parts a model reads.

#include <filesystem>
#include <set>
#include <vector>

#include "bondsim/graph/builtins.h"

namespace bondsim::cli {

class PartRecorder {
 public:
  PartRecorder();   // wraps the builtins in graph::builtin_registry()
  ~PartRecorder();  // puts the originals back
  PartRecorder(const PartRecorder&) = delete;
  PartRecorder& operator=(const PartRecorder&) = delete;

  const std::set<std::filesystem::path>& files() const { return files_; }  // canonical paths

 private:
  std::set<std::filesystem::path> files_;
  std::vector<graph::Builtin> saved_;
};

}  // namespace bondsim::cli
