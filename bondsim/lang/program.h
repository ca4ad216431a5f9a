#pragma once
// A model file with everything it imports: the parsed files and the table of
// component definitions they provide.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bondsim/lang/ast.h"

namespace bondsim::lang {

struct Program {
  std::vector<std::unique_ptr<FileAst>> files;            // files[0] is the model file
  std::map<std::string, const ComponentDef*> components;  // every `component`, by name
  const ComponentDef* model = nullptr;                    // the model file's `model`
};

// A MODEL argument: the path itself if it is a file, else `<path>.bgm`, else
// `<path>/<basename>.bgm` (so `models/abb_irb1600` names models/abb_irb1600/abb_irb1600.bgm).
// Throws SourceError listing the candidates tried.
std::filesystem::path resolve_model_path(const std::filesystem::path& model);

// Folders searched for `import NAME;` from a file in `importer_dir`, in order: that
// folder, the nearest models/lib above the model file, each of library_path, each
// folder of $BONDSIM_LIB (':'-separated), then the installed model library
// (<prefix>/share/bondsim/models/lib, found from the running program; layout/).
std::vector<std::filesystem::path> import_search_path(
    const std::filesystem::path& importer_dir, const std::filesystem::path& model_file,
    const std::vector<std::filesystem::path>& library_path);

// Reads and parses the model file and, transitively, its imports (each file once).
Program load_program(const std::filesystem::path& model_file,
                     const std::vector<std::filesystem::path>& library_path);

// Same, with the model file's text given (tests); imports still come from disk.
Program load_program_text(const std::string& text, const std::filesystem::path& model_file,
                          const std::vector<std::filesystem::path>& library_path);

}  // namespace bondsim::lang
