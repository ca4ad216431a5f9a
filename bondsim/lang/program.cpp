#include "bondsim/lang/program.h"

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "diagnostics/source_error.h"
#include "bondsim/lang/parser.h"
#include "layout/install_layout.h"

namespace bondsim::lang {

namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string read_text(const fs::path& p, const SourceLoc& from) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SourceError(from, "cannot read file '" + p.string() + "', expected a readable model file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path identity(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

}  // namespace

fs::path resolve_model_path(const fs::path& model) {
  std::vector<fs::path> tried{model};
  if (is_file(model)) return model;
  fs::path with_ext = model;
  with_ext += ".bgm";
  tried.push_back(with_ext);
  if (is_file(with_ext)) return with_ext;
  fs::path trimmed = model;
  if (!trimmed.has_filename()) trimmed = trimmed.parent_path();  // "models/abb_irb1600/"
  fs::path inside = trimmed / trimmed.filename();
  inside += ".bgm";
  tried.push_back(inside);
  if (is_file(inside)) return inside;
  std::vector<std::string> notes;
  for (const auto& t : tried) notes.push_back("tried " + t.string());
  throw SourceError(SourceLoc{model.string(), 0, 0},
                        "found no model file, expected a .bgm file or a folder holding <name>.bgm",
                        notes);
}

std::vector<fs::path> import_search_path(const fs::path& importer_dir, const fs::path& model_file,
                                         const std::vector<fs::path>& library_path) {
  std::vector<fs::path> dirs;
  dirs.push_back(importer_dir.empty() ? fs::path(".") : importer_dir);
  std::error_code ec;
  fs::path d = fs::absolute(model_file, ec).parent_path();
  for (; !d.empty(); d = d.parent_path()) {
    const fs::path lib = d / "models" / "lib";
    if (fs::is_directory(lib, ec)) {
      dirs.push_back(lib);
      break;
    }
    if (d == d.parent_path()) break;
  }
  for (const auto& l : library_path) dirs.push_back(l);
  if (const char* env = std::getenv("BONDSIM_LIB")) {
    std::string s(env);
    std::size_t b = 0;
    while (b <= s.size()) {
      std::size_t e = s.find(':', b);
      if (e == std::string::npos) e = s.size();
      if (e > b) dirs.emplace_back(s.substr(b, e - b));
      b = e + 1;
    }
  }
  if (const auto installed = layout::installed_library_dir()) dirs.push_back(*installed);
  return dirs;
}

namespace {

class Loader {
 public:
  Loader(fs::path model_file, const std::vector<fs::path>& library_path)
      : model_file_(std::move(model_file)), library_path_(library_path) {}

  Program run(const std::string* text) {
    load(model_file_, SourceLoc{model_file_.string(), 0, 0}, true, text);
    return std::move(prog_);
  }

 private:
  void load(const fs::path& file, const SourceLoc& from, bool is_model_file,
            const std::string* given = nullptr) {
    const fs::path id = identity(file);
    if (!seen_.insert(id).second) return;
    const std::string text = given ? *given : read_text(file, from);
    auto ast = std::make_unique<FileAst>(parse(text, file.lexically_normal().string()));
    FileAst& f = *ast;
    prog_.files.push_back(std::move(ast));
    for (const auto& c : f.components) {
      if (c.is_model) {
        if (!is_model_file)
          throw SourceError(c.loc, "found model " + c.name + " in an imported library file, expected only components",
                                {"imported at " + format_location(from)});
        if (prog_.model)
          throw SourceError(c.loc, "found a second model " + c.name + ", expected one model per file",
                                {"first model " + prog_.model->name + " at " + format_location(prog_.model->loc)});
        prog_.model = &c;
        continue;
      }
      auto [it, fresh] = prog_.components.emplace(c.name, &c);
      if (!fresh)
        throw SourceError(c.loc, "found a second definition of component " + c.name +
                                         ", expected one definition per name",
                              {"first defined at " + format_location(it->second->loc)});
    }
    if (is_model_file && !prog_.model)
      throw SourceError(SourceLoc{f.path, 1, 1},
                            "found no model in the model file, expected 'model NAME { ... }'");
    const fs::path dir = file.parent_path();
    for (const auto& im : f.imports) load(find_import(im, dir), im.loc, false);
  }

  fs::path find_import(const Import& im, const fs::path& dir) const {
    fs::path target(im.target);
    if (!im.quoted) target += ".bgm";
    if (target.is_absolute()) {
      if (is_file(target)) return target;
      throw SourceError(im.loc, "found no file " + target.string() + " for import '" +
                                        im.target + "', expected an existing file");
    }
    const auto dirs = import_search_path(dir, model_file_, library_path_);
    for (const auto& d : dirs)
      if (is_file(d / target)) return (d / target).lexically_normal();
    std::vector<std::string> notes;
    for (const auto& d : dirs) notes.push_back("searched " + d.string());
    throw SourceError(im.loc, "found no file " + target.string() + " for import '" + im.target +
                                      "', expected it in one of the folders searched",
                          notes);
  }

  fs::path model_file_;
  const std::vector<fs::path>& library_path_;
  Program prog_;
  std::set<fs::path> seen_;
};

}  // namespace

Program load_program(const fs::path& model_file, const std::vector<fs::path>& library_path) {
  return Loader(model_file, library_path).run(nullptr);
}

Program load_program_text(const std::string& text, const fs::path& model_file,
                          const std::vector<fs::path>& library_path) {
  return Loader(model_file, library_path).run(&text);
}

}  // namespace bondsim::lang
