// Stage 2 of elaboration: bond statements become edges between element/junction slots
// and component ports; edges joined through a component port merge into one bond; the
// dimension of every bond is inferred by union-find and checked.
#include <functional>
#include <numeric>
#include <stdexcept>

#include "diagnostics/source_error.h"
#include "bondsim/graph/elaborator.h"

namespace bondsim::graph::detail {

using lang::StmtKind;

int Elaborator::new_class() {
  uf_.push_back(static_cast<int>(uf_.size()));
  dims_.push_back(0);
  dim_why_.emplace_back();
  return static_cast<int>(uf_.size()) - 1;
}

int Elaborator::find(int c) {
  auto i = static_cast<std::size_t>(c);
  while (uf_[i] != static_cast<int>(i)) {
    uf_[i] = uf_[static_cast<std::size_t>(uf_[i])];
    i = static_cast<std::size_t>(uf_[i]);
  }
  return static_cast<int>(i);
}

void Elaborator::set_dim(int c, int dim, const SourceLoc& loc, const std::string& why) {
  const auto r = static_cast<std::size_t>(find(c));
  if (dims_[r] == 0) {
    dims_[r] = dim;
    dim_why_[r] = why + " with dimension " + std::to_string(dim) + " at " + format_location(loc);
    return;
  }
  if (dims_[r] != dim)
    throw SourceError(loc, "found dimension " + std::to_string(dim) + " (" + why +
                              "), expected dimension " + std::to_string(dims_[r]) + " of the bonds it joins",
                     {dim_why_[r]});
}

void Elaborator::unify(int a, int b, const SourceLoc& loc, const std::string& where) {
  const int ra = find(a), rb = find(b);
  if (ra == rb) return;
  const auto ia = static_cast<std::size_t>(ra), ib = static_cast<std::size_t>(rb);
  if (dims_[ia] && dims_[ib] && dims_[ia] != dims_[ib])
    throw SourceError(loc, "found a bond joining dimension " + std::to_string(dims_[ia]) + " and " +
                              std::to_string(dims_[ib]) + " (" + where +
                              "), expected equal dimensions at both ends",
                     {dim_why_[ia], dim_why_[ib]});
  if (!dims_[ib]) {
    dims_[ib] = dims_[ia];
    dim_why_[ib] = dim_why_[ia];
  }
  uf_[ia] = rb;
}

int Elaborator::new_domain_class() {
  duf_.push_back(static_cast<int>(duf_.size()));
  domain_.push_back(nullptr);
  domain_why_.emplace_back();
  return static_cast<int>(duf_.size()) - 1;
}

int Elaborator::domain_root(int c) {
  auto i = static_cast<std::size_t>(c);
  while (duf_[i] != static_cast<int>(i)) i = static_cast<std::size_t>(duf_[i] = duf_[static_cast<std::size_t>(duf_[i])]);
  return static_cast<int>(i);
}

void Elaborator::set_domain(int c, const Domain* d, const SourceLoc& loc, const std::string& why) {
  const auto r = static_cast<std::size_t>(domain_root(c));
  if (!domain_[r]) {
    domain_[r] = d;
    domain_why_[r] = why + " at " + format_location(loc);
  } else if (domain_[r] != d) {
    throw SourceError(loc, std::string("found domain ") + d->name + " (" + why + "), expected domain " +
                              domain_[r]->name + " of the bonds it joins",
                     {domain_why_[r]});
  }
}

void Elaborator::unify_domains(int a, int b, const SourceLoc& loc, const std::string& where) {
  const auto ra = static_cast<std::size_t>(domain_root(a)), rb = static_cast<std::size_t>(domain_root(b));
  if (ra == rb) return;
  if (domain_[ra] && domain_[rb] && domain_[ra] != domain_[rb])
    throw SourceError(loc, std::string("found a bond joining domains ") + domain_[ra]->name + " and " +
                              domain_[rb]->name + " (" + where + "), expected one domain (a TF or GY joins two)",
                     {domain_why_[ra], domain_why_[rb]});
  if (!domain_[rb]) {
    domain_[rb] = domain_[ra];
    domain_why_[rb] = domain_why_[ra];
  }
  duf_[ra] = static_cast<int>(rb);
}

void Elaborator::default_dims() {
  for (std::size_t i = 0; i < uf_.size(); ++i) {
    const auto r = static_cast<std::size_t>(find(static_cast<int>(i)));
    if (!dims_[r]) {
      dims_[r] = 1;
      dim_why_[r] = "no element fixes its dimension: scalar by default";
    }
  }
}

void Elaborator::connect_all(Instance& inst) {
  std::function<void(const Stmt&)> one = [&](const Stmt& s) {
    if (s.kind == StmtKind::Bond) connect(inst, s);
    if (s.kind == StmtKind::For) for_each_index(inst, s, one);
  };
  for (const Stmt& s : inst.def->body) one(s);
  for (auto& c : inst.children) connect_all(*c);
}

Attach Elaborator::resolve_end(Instance& inst, const lang::BondEnd& end, bool is_tail) {
  Attach a;
  a.loc = end.loc;
  a.text = end.text();
  const std::string scope = inst.path.empty() ? "model " + inst.type : inst.path;
  const std::string first = end.index ? array_element(inst, end.path[0], *end.index) : end.path[0];
  auto it = inst.symbols.find(first);
  if (it == inst.symbols.end() && !end.index && inst.symbols.count(first + "[1]"))
    throw SourceError(end.loc, "found array '" + first + "' in a bond, expected one of its elements, " + first +
                                   "[k]");
  if (it == inst.symbols.end())
    throw SourceError(end.loc, "found unknown name '" + first + "' in a bond, expected an element, "
                              "junction or port of " + scope);
  const Symbol& sym = it->second;
  auto too_long = [&](std::size_t allowed) {
    if (end.path.size() > allowed)
      throw SourceError(end.loc, "found bond end '" + a.text + "', expected " +
                                    (allowed == 1 ? "'" + end.path[0] + "' alone"
                                                  : "'" + end.path[0] + ".PORT'"));
  };
  switch (sym.kind) {
    case Symbol::Kind::Node: {
      RawNode& n = nodes_[static_cast<std::size_t>(sym.node)];
      a.node = sym.node;
      if (is_junction(n.kind)) {
        too_long(1);
        a.slot = -1;  // a new slot, appended by attach()
      } else if (is_two_port(n.kind)) {
        too_long(2);
        if (end.path.size() == 2) {
          if (end.path[1] == "p1") a.slot = 0;
          else if (end.path[1] == "p2") a.slot = 1;
          else
            throw SourceError(end.loc, "found port '" + end.path[1] + "' of " + kind_name(n.kind) +
                                          " element " + n.path + ", expected p1 or p2");
        } else {
          a.slot = is_tail ? 1 : 0;  // power enters at p1 and leaves at p2
        }
      } else {
        too_long(1);
        a.slot = 0;
      }
      return a;
    }
    case Symbol::Kind::Port:
      too_long(1);
      a.node = sym.node;
      a.slot = 0;
      a.inner = true;
      return a;
    case Symbol::Kind::Child: {
      Instance& c = *sym.child;
      std::string port;
      if (end.path.size() == 1) {
        if (c.ports.size() != 1)
          throw SourceError(end.loc, "found instance '" + a.text + "' of component " + c.type + " with " +
                                        std::to_string(c.ports.size()) + " ports, expected " +
                                        (c.ports.empty() ? std::string("a component with ports")
                                                         : "'" + a.text + ".PORT'"));
        port = c.ports[0];
      } else {
        too_long(2);
        port = end.path[1];
      }
      auto pit = c.symbols.find(port);
      if (pit == c.symbols.end() || pit->second.kind != Symbol::Kind::Port) {
        std::string list;
        for (const auto& p : c.ports) list += (list.empty() ? "" : ", ") + p;
        throw SourceError(end.loc, "found unknown port '" + port + "' of " + c.path + " (component " + c.type +
                                      "), expected " + (list.empty() ? std::string("no ports") : "one of: " + list));
      }
      a.node = pit->second.node;
      a.slot = 0;
      a.inner = false;
      return a;
    }
    default:
      throw SourceError(end.loc, "found '" + end.path[0] + "', which is not an element, junction or port, in a bond" +
                                    std::string(", expected an element, junction or port of ") + scope);
  }
}

void Elaborator::attach(int edge, const Attach& a0, bool is_tail) {
  Edge& e = edges_[static_cast<std::size_t>(edge)];
  Attach a = a0;
  RawNode& n = nodes_[static_cast<std::size_t>(a.node)];
  auto already = [&](int other) {
    const Edge& o = edges_[static_cast<std::size_t>(other)];
    throw SourceError(a.loc, "found a second bond at '" + a.text + "', expected one bond per port" +
                                (n.kind == Kind::Pass ? "" : " of an element (junctions take many)"),
                     {"first bond at " + format_location(o.loc)});
  };
  int cls = -1, dcls = -1;
  if (n.kind == Kind::Pass) {
    int& slot = a.inner ? n.inner_edge : n.outer_edge;
    if (slot >= 0) already(slot);
    slot = edge;
    cls = n.slot_class[0];
    dcls = n.slot_domain[0];
  } else if (is_junction(n.kind)) {
    a.slot = static_cast<int>(n.slot_edge.size());
    n.slot_edge.push_back(edge);
    cls = n.slot_class[0];
    dcls = n.slot_domain[0];
  } else {
    int& slot = n.slot_edge[static_cast<std::size_t>(a.slot)];
    if (slot >= 0) already(slot);
    slot = edge;
    cls = n.slot_class[static_cast<std::size_t>(a.slot)];
    dcls = n.slot_domain[static_cast<std::size_t>(a.slot)];
  }
  (is_tail ? e.tail : e.head) = a;
  unify(e.dim_class, cls, a.loc, "at '" + a.text + "'");
  unify_domains(e.domain_class, dcls, a.loc, "at '" + a.text + "'");
}

void Elaborator::connect(Instance& inst, const Stmt& s) {
  for (std::size_t k = 0; k + 1 < s.chain.size(); ++k) {
    const lang::BondEnd& from = s.forward[k] ? s.chain[k] : s.chain[k + 1];
    const lang::BondEnd& to = s.forward[k] ? s.chain[k + 1] : s.chain[k];
    Attach tail = resolve_end(inst, from, true);
    Attach head = resolve_end(inst, to, false);
    Edge e;
    e.loc = s.arrow_locs[k];
    e.dim_class = new_class();
    e.domain_class = new_domain_class();
    const int id = static_cast<int>(edges_.size());
    edges_.push_back(e);
    attach(id, tail, true);
    attach(id, head, false);
    if (!s.name.empty()) inst.symbols.at(s.name).node = id;
  }
}

void Elaborator::check_connected() {
  for (const RawNode& n : nodes_) {
    if (n.kind == Kind::Pass) {
      if (n.outer_edge < 0) {
        const Instance& c = *n.port_of;
        throw SourceError(c.loc, "found port '" + n.name + "' of " + c.path + " (component " + c.type +
                                    ") not connected, expected a bond to " + n.path,
                         {"port declared at " + format_location(n.loc)});
      }
    } else if (is_junction(n.kind)) {
      if (n.slot_edge.empty())
        throw SourceError(n.loc, "found junction " + n.path + " without bonds, expected at least one bond");
    } else {
      for (std::size_t i = 0; i < n.slot_edge.size(); ++i)
        if (n.slot_edge[i] < 0)
          throw SourceError(n.loc, std::string("found ") +
                                      (is_two_port(n.kind) ? (i == 0 ? "port p1 of " : "port p2 of ") : "") +
                                      kind_name(n.kind) + " element " + n.path +
                                      " not connected, expected a bond to it");
    }
  }
}

void Elaborator::merge_bonds() {
  // Union of edges that meet at a component port from both sides.
  std::vector<int> uf(edges_.size());
  std::iota(uf.begin(), uf.end(), 0);
  std::function<int(int)> root = [&](int x) {
    while (uf[static_cast<std::size_t>(x)] != x) x = uf[static_cast<std::size_t>(x)] = uf[static_cast<std::size_t>(uf[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const RawNode& n : nodes_)
    if (n.kind == Kind::Pass && n.inner_edge >= 0)
      uf[static_cast<std::size_t>(root(n.inner_edge))] = root(n.outer_edge);

  auto terminal = [&](const Attach& a) {
    const RawNode& n = nodes_[static_cast<std::size_t>(a.node)];
    return n.kind != Kind::Pass || (!a.inner && n.inner_edge < 0);
  };
  std::vector<bool> done(edges_.size(), false);
  // The first terminal end of each class, where its walk begins (+1: tail, -1: head).
  std::vector<int> first(edges_.size(), 0);
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    int& f = first[static_cast<std::size_t>(root(static_cast<int>(k)))];
    if (f) continue;
    if (terminal(edges_[k].tail)) f = static_cast<int>(k) + 1;
    else if (terminal(edges_[k].head)) f = -static_cast<int>(k) - 1;
  }
  for (std::size_t start = 0; start < edges_.size(); ++start) {
    if (done[start]) continue;
    const int f = first[static_cast<std::size_t>(root(static_cast<int>(start)))];
    const int e0 = f > 0 ? f - 1 : -f - 1;
    const bool e0_from_tail = f > 0;
    if (f == 0) throw std::logic_error("merge_bonds: a chain of port edges without a terminal");
    NetBond b;
    const int bid = static_cast<int>(bonds_.size());
    Edge* cur = &edges_[static_cast<std::size_t>(e0)];
    b.loc = cur->loc;
    b.dim_class = cur->dim_class;
    b.domain_class = cur->domain_class;
    int s = 1;  // current segment's flow = s * merged flow; merged reference = first segment
    bool from_tail = e0_from_tail;
    const Attach& A = from_tail ? cur->tail : cur->head;
    b.a_node = A.node;
    b.a_slot = A.slot;
    b.a_sigma = from_tail ? -1 : 1;
    for (;;) {
      cur->bond = bid;
      cur->sign = s;
      done[static_cast<std::size_t>(cur - edges_.data())] = true;
      const Attach& O = from_tail ? cur->head : cur->tail;  // the far end
      const bool into_O = from_tail;                        // this segment's arrow points at O
      RawNode& on = nodes_[static_cast<std::size_t>(O.node)];
      if (terminal(O)) {
        b.b_node = O.node;
        b.b_slot = O.slot;
        b.b_sigma = s * (into_O ? 1 : -1);
        break;
      }
      // A pass-through port: continue on the other side.
      const int next = O.inner ? on.outer_edge : on.inner_edge;
      Edge& nx = edges_[static_cast<std::size_t>(next)];
      const bool next_from_tail = nx.tail.node == O.node && nx.tail.inner != O.inner;
      const int s_next = (into_O == next_from_tail) ? s : -s;
      // Power into the component through this port, in merged terms.
      const bool outer_is_cur = !O.inner;
      const Edge& outer = outer_is_cur ? *cur : nx;
      const int s_outer = outer_is_cur ? s : s_next;
      const bool outer_into_port = outer.head.node == O.node && !outer.head.inner;
      on.bond = bid;
      on.sigma = s_outer * (outer_into_port ? 1 : -1);
      cur = &nx;
      s = s_next;
      from_tail = next_from_tail;
    }
    bonds_.push_back(std::move(b));
  }
  // Record, for every terminal, which bond reaches each slot and with which sign.
  for (RawNode& n : nodes_) {
    n.slot_bond.assign(n.slot_edge.size(), -1);
    n.slot_sigma.assign(n.slot_edge.size(), 1);
  }
  for (std::size_t i = 0; i < bonds_.size(); ++i) {
    const NetBond& b = bonds_[i];
    for (int end = 0; end < 2; ++end) {
      const int node = end ? b.b_node : b.a_node;
      const int slot = end ? b.b_slot : b.a_slot;
      const int sigma = end ? b.b_sigma : b.a_sigma;
      RawNode& n = nodes_[static_cast<std::size_t>(node)];
      if (n.kind == Kind::Pass) {
        n.bond = static_cast<int>(i);
        n.sigma = sigma;
      } else {
        n.slot_bond[static_cast<std::size_t>(slot)] = static_cast<int>(i);
        n.slot_sigma[static_cast<std::size_t>(slot)] = sigma;
      }
    }
  }
}

}  // namespace bondsim::graph::detail
