#include "bondsim/graph/load_model.h"

#include "diagnostics/source_error.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph {

namespace detail {


LoadedModel Elaborator::run() {
  instantiate(*prog_.model, nullptr, nullptr, "");
  sys_.name = prog_.model->name;
  std::vector<std::string> set_keys;
  for (const auto& [key, value] : opts_.parameter_overrides) set_keys.push_back(key);
  for (const auto& [key, text] : opts_.parameter_expressions) set_keys.push_back(key);
  for (const auto& key : set_keys) {
    if (used_overrides_.count(key)) continue;
    std::string known;
    for (const auto& line : sys_.parameters) known += (known.empty() ? "" : ", ") + line.substr(0, line.find(" = "));
    throw SourceError(SourceLoc{model_file_.string(), 0, 0},
                     "found --set " + key + ", which names no parameter of the model, expected one of: " +
                         (known.empty() ? std::string("(the model has no parameters)") : known));
  }
  for (auto& n : nodes_) constant_element_args(n);
  connect_all(*root_);
  check_connected();
  merge_bonds();
  name_bonds();
  evaluate_element_args();
  for (auto& n : nodes_) {
    if (n.kind == Kind::Pass) continue;
    if (is_junction(n.kind)) junction_equations(n);
    else element_equations(n);
  }
  statement_equations(*root_);
  for (auto& b : bonds_) ensure_bond_vars(b);  // bonds only component equations might use
  LoadedModel out;
  build_graph(out.graph);
  out.system = std::move(sys_);
  return out;
}

void Elaborator::name_bonds() {
  std::set<std::string> taken;
  for (NetBond& b : bonds_) {
    const RawNode& A = nodes_[static_cast<std::size_t>(b.a_node)];
    const RawNode& B = nodes_[static_cast<std::size_t>(b.b_node)];
    auto element_name_of = [](const RawNode& n, int slot) {
      return n.path + (is_two_port(n.kind) ? (slot == 0 ? ".p1" : ".p2") : "");
    };
    std::string name;
    // A component's equation port names its bond best, then an element, preferring the
    // end the power flows into (usually the storage or dissipation).
    if (B.kind == Kind::Pass) name = B.path;
    else if (A.kind == Kind::Pass) name = A.path;
    else if (!is_junction(B.kind) && b.b_sigma > 0) name = element_name_of(B, b.b_slot);
    else if (!is_junction(A.kind) && b.a_sigma > 0) name = element_name_of(A, b.a_slot);
    else if (!is_junction(B.kind)) name = element_name_of(B, b.b_slot);
    else if (!is_junction(A.kind)) name = element_name_of(A, b.a_slot);
    else name = "bond(" + A.path + "," + B.path + ")";
    std::string unique = name;
    for (int k = 2; !taken.insert(unique).second; ++k) unique = name + "#" + std::to_string(k);
    b.name = unique;
  }
}

void Elaborator::build_graph(BondGraph& g) {
  g.clusters = clusters_;
  auto map_kind = [](Kind k) {
    switch (k) {
      case Kind::Se: return NodeKind::Se;
      case Kind::Sf: return NodeKind::Sf;
      case Kind::I: return NodeKind::I;
      case Kind::C: return NodeKind::C;
      case Kind::R: return NodeKind::R;
      case Kind::TF: return NodeKind::TF;
      case Kind::GY: return NodeKind::GY;
      case Kind::MTF: return NodeKind::MTF;
      case Kind::MGY: return NodeKind::MGY;
      case Kind::Zero: return NodeKind::Zero;
      case Kind::One: return NodeKind::One;
      case Kind::Pass: break;
    }
    return NodeKind::Equations;
  };
  std::map<const Instance*, int> eq_node;
  for (RawNode& n : nodes_) {
    if (n.kind == Kind::Pass) {
      if (n.inner_edge >= 0) continue;  // pass-through: merged away
      auto [it, fresh] = eq_node.emplace(n.port_of, static_cast<int>(g.nodes.size()));
      if (fresh) {
        Node node;
        node.kind = NodeKind::Equations;
        node.path = n.port_of->path;
        node.name = n.port_of->decl ? n.port_of->decl->name : n.port_of->type;
        node.cluster = n.port_of->cluster;
        node.where = n.port_of->loc;
        g.nodes.push_back(std::move(node));
      }
      Node& node = g.nodes[static_cast<std::size_t>(it->second)];
      n.graph_node = it->second;
      n.graph_port = static_cast<int>(node.ports.size());
      node.ports.push_back(n.name);
      continue;
    }
    Node node;
    node.kind = map_kind(n.kind);
    node.path = n.path;
    node.name = n.name;
    node.cluster = n.owner->cluster;
    node.where = n.loc;
    if (is_junction(n.kind)) node.ports.assign(n.slot_edge.size(), "");
    else if (is_two_port(n.kind)) node.ports = {"p1", "p2"};
    else node.ports = {"p"};
    n.graph_node = static_cast<int>(g.nodes.size());
    g.nodes.push_back(std::move(node));
  }
  for (const NetBond& b : bonds_) {
    Bond out;
    auto end = [&](int node, int slot, int sigma) {
      const RawNode& n = nodes_[static_cast<std::size_t>(node)];
      BondEnd e;
      e.node = n.graph_node;
      e.port = n.kind == Kind::Pass ? n.graph_port : slot;
      e.power_in = sigma > 0;
      return e;
    };
    out.a = end(b.a_node, b.a_slot, b.a_sigma);
    out.b = end(b.b_node, b.b_slot, b.b_sigma);
    // Present the bond in its power direction when it has one.
    if (out.a.power_in && !out.b.power_in) std::swap(out.a, out.b);
    out.dim = static_cast<int>(b.e.size());
    out.name = b.name;
    out.e = b.e;
    out.f = b.f;
    out.where = b.loc;
    g.bonds.push_back(std::move(out));
  }
}

}  // namespace detail

const char* node_kind_name(NodeKind k) {
  switch (k) {
    case NodeKind::Se: return "Se";
    case NodeKind::Sf: return "Sf";
    case NodeKind::I: return "I";
    case NodeKind::C: return "C";
    case NodeKind::R: return "R";
    case NodeKind::TF: return "TF";
    case NodeKind::GY: return "GY";
    case NodeKind::MTF: return "MTF";
    case NodeKind::MGY: return "MGY";
    case NodeKind::Zero: return "0";
    case NodeKind::One: return "1";
    case NodeKind::Equations: return "eq";
  }
  return "?";
}

LoadedModel load_model(const std::filesystem::path& model, const LoadOptions& options) {
  const std::filesystem::path file = lang::resolve_model_path(model);
  const lang::Program prog = lang::load_program(file, options.library_path);
  return detail::Elaborator(prog, file, options).run();
}

LoadedModel load_model_text(const std::string& text, const std::filesystem::path& file,
                            const LoadOptions& options) {
  const lang::Program prog = lang::load_program_text(text, file, options.library_path);
  return detail::Elaborator(prog, file, options).run();
}

}  // namespace bondsim::graph
