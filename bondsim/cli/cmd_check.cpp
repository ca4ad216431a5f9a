// `bondsim check MODEL`: what the model turns into — equations, states, algebraic
// unknowns, parameters — after alias elimination and index reduction.
#include <iostream>
#include <memory>

#include "bondsim/cli/commands.h"
#include "bondsim/cli/model_args.h"
#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/load_model.h"

namespace bondsim::cli {

namespace {

std::string loc(const SourceLoc& w) {
  if (w.file.empty()) return "";
  return " (" + w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ")";
}

std::string unknown_line(const dae::DaeUnknown& u) {
  std::string s = "  " + u.name;
  if (!u.unit.empty()) s += " [" + u.unit + "]";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", u.start);
  s += std::string(", start ") + buf + (u.start_fixed ? " (fixed)" : " (guess)");
  return s;
}

int check_command(const ModelArgs& a) {
  const graph::LoadedModel loaded = graph::load_model(a.model, load_options(a));
  const dae::System& sys = loaded.system;
  const dae::CompiledDae model(dae::analyse(sys));
  const dae::IndexOneDae& d = model.dae();
  std::ostream& o = std::cout;
  std::size_t states = 0;
  for (const auto& u : d.unknowns) states += u.differential ? 1 : 0;
  o << "model " << d.name << "\n";
  o << "  model equations: " << sys.eqs.size() << ", unknowns: " << sys.vars.size()
    << ", aliases eliminated: " << d.stats.aliases
    << ", explicit unknowns substituted: " << d.stats.explicit_eliminated << "\n";
  o << "  solved system: " << d.equations.size() << " equations, " << states << " states, "
    << d.unknowns.size() - states << " algebraic unknowns, " << model.jacobian_entries().size()
    << " Jacobian nonzeros\n";
  o << "  index reduction: " << d.stats.differentiated << " equations differentiated (at most "
    << d.stats.max_differentiations << " times), " << d.constraints.size()
    << " constraints enforced at initialisation\n";
  o << "  events: " << model.relations().size() << " relations\n";

  o << "states:\n";
  for (const auto& u : d.unknowns)
    if (u.differential) o << unknown_line(u) << "\n";
  o << "algebraic unknowns:\n";
  for (const auto& u : d.unknowns)
    if (!u.differential) o << unknown_line(u) << "\n";
  o << "parameters:\n";
  for (const auto& p : sys.parameters) o << "  " << p << "\n";
  o << "equations:\n";
  for (const auto& e : d.equations) o << "  " << e.origin << loc(e.where) << ": 0 = " << d.text(e.residual) << "\n";
  if (!d.constraints.empty()) {
    o << "constraints (enforced at initialisation, restarts and after every step):\n";
    for (const auto& e : d.constraints)
      o << "  " << e.origin << loc(e.where) << ": 0 = " << d.text(e.residual) << "\n";
  }
  if (!model.relations().empty()) {
    o << "event relations:\n";
    for (const auto& r : model.relations()) o << "  " << d.text(r.node) << loc(r.where) << "\n";
  }
  o << "eliminated unknowns (aliases, then explicit ones):\n";
  for (const auto& s : d.aliases) o << "  " << s << "\n";
  o << "outputs:\n";
  for (const auto& out : d.outputs) o << "  " << out.column << " = " << d.text(out.value) << "\n";
  if (!d.inputs.empty()) {
    o << "inputs:\n";
    for (const auto& in : d.inputs) o << "  " << in.name << " (initially " << in.initial << ")\n";
  }
  for (const auto& w : d.warnings) std::cerr << "bondsim: warning: " << w << "\n";
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ModelArgs>();
  CLI::App* sub = app.add_subcommand("check", "analyse a model: equations, states, algebraic unknowns, parameters");
  add_model_args(*sub, *a);
  sub->callback([a, &exit_code] { exit_code = check_command(*a); });
}

}  // namespace bondsim::cli
