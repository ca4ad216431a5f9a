// `bondsim export fmu MODEL --out NAME.fmu [--lib DIR]...`: an FMI 2.0 co-simulation FMU
// of the model (docs/fmi.md).  The archive holds
//   modelDescription.xml            the model's outputs, inputs and scalar parameters
//   binaries/linux64/NAME.so        the FMU library (bondsim_fmu.so beside this program)
//   resources/bondsim-model.txt     the model file's path inside resources/
//   resources/model/                the model file, the files it imports from its folder,
//                                   and parts/ with the part meshes its builtins read
//   resources/lib/                  the files it imports from elsewhere (the multibody library)
// The FMU parses and compiles the model from resources/ when it is instantiated.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "bondsim/cli/commands.h"
#include "bondsim/cli/part_recorder.h"
#include "bondsim/cli/zip_archive.h"
#include "bondsim/dae/analysis.h"
#include "bondsim/fmi/fmu_variables.h"
#include "bondsim/fmi/model_description.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/lang/program.h"
#include "diagnostics/source_error.h"
#include "layout/install_layout.h"

namespace bondsim::cli {

namespace {

namespace fs = std::filesystem;

struct ExportArgs {
  std::string model;
  std::vector<std::string> libs;
  std::string out;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

int export_fmu(const ExportArgs& a) {
  const fs::path out(a.out);
  const std::string id = out.stem().string();
  if (out.extension() != ".fmu" || !identifier(id))
    throw std::runtime_error("--out: '" + a.out + "', expected NAME.fmu with NAME a C identifier (the model "
                             "identifier: letters, digits, _)");
  const auto bin = layout::program_dir();
  const fs::path library = bin ? *bin / "bondsim_fmu.so" : fs::path("bondsim_fmu.so");
  if (!fs::is_regular_file(library))
    throw std::runtime_error("found no FMU library " + library.string() +
                             ", expected bondsim_fmu.so beside the bondsim program (built with BONDSIM_BUILD_FMU)");

  graph::LoadOptions opts;
  for (const auto& d : a.libs) opts.library_path.emplace_back(d);
  const fs::path model_file = lang::resolve_model_path(a.model);
  PartRecorder parts;
  const graph::LoadedModel loaded = graph::load_model(model_file, opts);
  // Analysed here so that a model the FMU could not compile fails now, with its message.
  const dae::IndexOneDae analysed = dae::analyse(loaded.system);
  for (const auto& w : analysed.warnings) std::cerr << "bondsim: warning: " << w << "\n";
  const lang::Program program = lang::load_program(model_file, opts.library_path);

  ZipArchive fmu;
  const fs::path model_dir = fs::canonical(model_file).parent_path();
  const std::string model_entry = "model/" + model_file.filename().string();
  for (const auto& file : program.files) {
    for (const auto& imp : file->imports)
      if (imp.quoted && imp.target.find('/') != std::string::npos)
        throw SourceError(imp.loc, "found import \"" + imp.target + "\" with a folder, expected imports by name "
                                   "or of files beside the importer in a model to export (the FMU keeps no folders)");
    const fs::path p = fs::canonical(file->path);
    const bool beside = p.parent_path() == model_dir;
    fmu.add("resources/" + std::string(beside ? "model/" : "lib/") + p.filename().string(), read_file(p));
  }
  for (const auto& part : parts.files()) fmu.add("resources/model/parts/" + part.filename().string(), read_file(part));
  fmu.add("resources/bondsim-model.txt", model_entry + "\n");

  const auto variables = fmi::fmu_variables(loaded.system);
  fmi::DescriptionHeader h;
  h.model_identifier = id;
  h.model_name = loaded.system.name;
  h.guid = fmi::fmu_guid(loaded.system.name, variables);
  h.description = "bond-graph model " + loaded.system.name + " (" + model_file.filename().string() +
                  "), exported by bondsim";
  const auto& d = loaded.system.defaults;
  h.stop_time = d.t_end;
  h.tolerance = d.rtol;
  h.step_size = d.output_interval ? d.output_interval
                                  : (d.t_end ? std::optional<double>(*d.t_end / 1000.0) : std::nullopt);
  fmu.add("modelDescription.xml", fmi::model_description_xml(variables, h));
  fmu.add("binaries/linux64/" + id + ".so", read_file(library));
  fmu.write(out);
  std::size_t n_out = 0, n_in = 0, n_par = 0;
  for (const auto& v : variables)
    (v.causality == fmi::Causality::Output ? n_out : v.causality == fmi::Causality::Input ? n_in : n_par)++;
  std::cout << "bondsim: wrote " << a.out << ": " << n_out << " outputs, " << n_in << " inputs, " << n_par
            << " parameters, " << program.files.size() << " model files, " << parts.files().size() << " parts\n";
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("export", "export a model for other tools");
  sub->require_subcommand(1);
  auto a = std::make_shared<ExportArgs>();
  CLI::App* fmu = sub->add_subcommand("fmu", "an FMI 2.0 co-simulation FMU of the model (docs/fmi.md)");
  fmu->add_option("MODEL", a->model,
                  "model file: PATH, PATH.bgm or PATH/<basename>.bgm (e.g. models/impact_pendulum)")
      ->required();
  fmu->add_option("--lib", a->libs, "extra folder for the model's imports (repeatable)");
  fmu->add_option("--out", a->out, "the FMU to write, NAME.fmu (NAME is its model identifier)")->required();
  fmu->callback([a, &exit_code] { exit_code = export_fmu(*a); });
}

}  // namespace bondsim::cli
