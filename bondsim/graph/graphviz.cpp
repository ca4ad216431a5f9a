#include "bondsim/graph/graphviz.h"

#include <sstream>
#include <vector>

namespace bondsim::graph {

namespace {

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

class DotWriter {
 public:
  explicit DotWriter(const BondGraph& g) : g_(g), children_(g.clusters.size()), members_(g.clusters.size()) {
    for (std::size_t i = 0; i < g.clusters.size(); ++i)
      if (g.clusters[i].parent >= 0) children_[static_cast<std::size_t>(g.clusters[i].parent)].push_back(static_cast<int>(i));
    for (std::size_t i = 0; i < g.nodes.size(); ++i)
      members_[static_cast<std::size_t>(g.nodes[i].cluster)].push_back(static_cast<int>(i));
  }

  std::string run(const std::string& title) {
    o_ << "digraph " << quote(title) << " {\n";
    o_ << "  graph [rankdir=LR, fontname=\"Helvetica\", label=" << quote(title) << ", labelloc=t];\n";
    o_ << "  node [fontname=\"Helvetica\", shape=plaintext, margin=0.05, width=0, height=0];\n";
    o_ << "  edge [arrowhead=lvee, arrowsize=0.9];\n";
    if (!g_.clusters.empty()) body(0, "  ");
    for (const Bond& b : g_.bonds) edge(b);
    o_ << "}\n";
    return o_.str();
  }

 private:
  void node(int i, const std::string& ind) {
    const Node& n = g_.nodes[static_cast<std::size_t>(i)];
    o_ << ind << "n" << i << " [";
    switch (n.kind) {
      case NodeKind::Zero:
      case NodeKind::One:
        o_ << "label=" << quote(node_kind_name(n.kind)) << ", xlabel=" << quote(n.name) << ", fontsize=16";
        break;
      case NodeKind::Equations:
        o_ << "shape=box, style=rounded, label=" << quote(n.name + "\n(equations)");
        break;
      default:
        o_ << "label=" << quote(std::string(node_kind_name(n.kind)) + ":" + n.name);
        break;
    }
    o_ << ", tooltip=" << quote(n.path + "  " + n.where.file + ":" + std::to_string(n.where.line)) << "];\n";
  }

  void body(int c, const std::string& ind) {
    for (int i : members_[static_cast<std::size_t>(c)]) node(i, ind);
    for (int k : children_[static_cast<std::size_t>(c)]) {
      const Cluster& cl = g_.clusters[static_cast<std::size_t>(k)];
      const std::string name = cl.path.substr(cl.path.rfind('.') == std::string::npos ? 0 : cl.path.rfind('.') + 1);
      o_ << ind << "subgraph cluster_" << k << " {\n";
      o_ << ind << "  label=" << quote(name + " : " + cl.component) << "; style=rounded; color=gray50;\n";
      body(k, ind + "  ");
      o_ << ind << "}\n";
    }
  }

  void edge(const Bond& b) {
    o_ << "  n" << b.a.node << " -> n" << b.b.node << " [";
    std::vector<std::string> attrs;
    if (b.a.power_in && b.b.power_in) attrs.push_back("dir=both, arrowtail=lvee");
    else if (!b.a.power_in && !b.b.power_in) attrs.push_back("dir=none");
    if (b.dim > 1) attrs.push_back("penwidth=2.2, label=" + quote(std::to_string(b.dim)));
    auto port_label = [&](const BondEnd& e) {
      const Node& n = g_.nodes[static_cast<std::size_t>(e.node)];
      const bool named = n.kind == NodeKind::TF || n.kind == NodeKind::GY || n.kind == NodeKind::MTF ||
                         n.kind == NodeKind::MGY || (n.kind == NodeKind::Equations && n.ports.size() > 1);
      return named ? n.ports[static_cast<std::size_t>(e.port)] : std::string();
    };
    if (!port_label(b.a).empty()) attrs.push_back("taillabel=" + quote(port_label(b.a)) + ", fontsize=9");
    if (!port_label(b.b).empty()) attrs.push_back("headlabel=" + quote(port_label(b.b)) + ", fontsize=9");
    attrs.push_back("tooltip=" + quote(b.name));
    for (std::size_t i = 0; i < attrs.size(); ++i) o_ << (i ? ", " : "") << attrs[i];
    o_ << "];\n";
  }

  const BondGraph& g_;
  std::vector<std::vector<int>> children_, members_;
  std::ostringstream o_;
};

}  // namespace

std::string to_dot(const BondGraph& g, const std::string& title) { return DotWriter(g).run(title); }

}  // namespace bondsim::graph
