// Stage 1 of elaboration: component instances, parameters, and the declarations of
// their bodies (elements, junctions, ports, signals, variables).
#include <charconv>
#include <cstdio>

#include "diagnostics/source_error.h"
#include "bondsim/dae/contact_signals.h"
#include "bondsim/graph/elaborator.h"
#include "bondsim/lang/parser.h"

namespace bondsim::graph::detail {

using lang::StmtKind;

std::string element_name(std::size_t i, int rows, int cols) {
  if (rows * cols == 1) return "";
  if (cols == 1) return "[" + std::to_string(i + 1) + "]";
  const std::size_t c = static_cast<std::size_t>(cols);
  return "[" + std::to_string(i / c + 1) + "," + std::to_string(i % c + 1) + "]";
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Se: return "Se";
    case Kind::Sf: return "Sf";
    case Kind::I: return "I";
    case Kind::C: return "C";
    case Kind::R: return "R";
    case Kind::TF: return "TF";
    case Kind::GY: return "GY";
    case Kind::MTF: return "MTF";
    case Kind::MGY: return "MGY";
    case Kind::Zero: return "0";
    case Kind::One: return "1";
    case Kind::Pass: return "port";
  }
  return "?";
}

bool is_junction(Kind k) { return k == Kind::Zero || k == Kind::One; }
bool is_two_port(Kind k) { return k == Kind::TF || k == Kind::GY || k == Kind::MTF || k == Kind::MGY; }

namespace {

struct ElementSpec {
  const char* type;
  Kind kind;
  const char* primary;
  std::vector<std::string> args;
};

const std::vector<ElementSpec>& element_specs() {
  static const std::vector<ElementSpec> specs = {
      {"Se", Kind::Se, "e", {"e", "domain"}},
      {"Sf", Kind::Sf, "f", {"f", "domain"}},
      {"I", Kind::I, "I", {"I", "f", "f0", "p0", "domain"}},
      {"C", Kind::C, "C", {"C", "k", "e", "q0", "domain"}},
      {"R", Kind::R, "R", {"R", "e", "f", "domain"}},
      {"TF", Kind::TF, "m", {"m", "domain", "domain2"}},
      {"MTF", Kind::MTF, "m", {"m", "domain", "domain2"}},
      {"GY", Kind::GY, "r", {"r", "domain", "domain2"}},
      {"MGY", Kind::MGY, "r", {"r", "domain", "domain2"}},
  };
  return specs;
}

const ElementSpec* find_spec(const std::string& type) {
  for (const auto& s : element_specs())
    if (type == s.type) return &s;
  return nullptr;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// The shortest text that reads back to the same double (0.1, not 0.10000000000000001).
std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string value_text(const ExprPool& pool, const Value& v) {
  if (v.is_string) return "\"" + v.str + "\"";
  auto num = [&](ExprId id) {
    return pool.is_const(id) ? number_text(pool.node(id).value) : std::string("?");
  };
  if (v.is_scalar()) return num(v.e[0]);
  std::string s = "[";
  for (int i = 0; i < v.rows; ++i) {
    for (int j = 0; j < v.cols; ++j) s += (j ? ", " : "") + num(v.at(i, j));
    if (i + 1 < v.rows) s += "; ";
  }
  return s + "]";
}

// Names every element can carry; junctions, components and elements share one namespace.
bool reserved(const std::string& name) { return name == "t" || name == "pi"; }

}  // namespace

Elaborator::Elaborator(const lang::Program& prog, const std::filesystem::path& model_file,
                       const LoadOptions& opts)
    : prog_(prog), model_file_(model_file), opts_(opts), alg_(sys_.pool), ddt_(dae::model_time_derivative(sys_.pool)) {}

void Elaborator::declare_symbol(Instance& inst, const std::string& name, Symbol sym) {
  if (reserved(name))
    throw SourceError(sym.loc, "found '" + name + "' as a declared name, expected another name ('" +
                                  name + "' is " + (name == "t" ? "the time" : "the constant pi") + ")");
  if (auto it = inst.symbols.find(name); it != inst.symbols.end())
    throw SourceError(sym.loc, "found a second declaration of '" + name + "', expected one per name in " +
                                  (inst.path.empty() ? std::string("the model") : inst.path),
                     {"first declared at " + format_location(it->second.loc)});
  inst.symbols.emplace(name, std::move(sym));
}

std::vector<std::uint32_t> Elaborator::new_vars(const std::string& name, int rows, int cols,
                                                const std::string& unit,
                                                const std::vector<double>& start, bool fixed,
                                                const SourceLoc& loc) {
  std::vector<std::uint32_t> out;
  const std::size_t n = static_cast<std::size_t>(rows * cols);
  for (std::size_t i = 0; i < n; ++i) {
    dae::Variable v;
    v.name = name + element_name(i, rows, cols);
    v.unit = unit;
    v.start = start.empty() ? 0.0 : (start.size() == 1 ? start[0] : start[i]);
    v.start_fixed = fixed;
    v.where = loc;
    out.push_back(static_cast<std::uint32_t>(sys_.vars.size()));
    sys_.vars.push_back(std::move(v));
  }
  return out;
}

Instance* Elaborator::instantiate(const lang::ComponentDef& def, Instance* parent,
                                  const Stmt* decl, const std::string& path) {
  for (std::size_t i = 0; i < def_stack_.size(); ++i) {
    if (def_stack_[i] != &def) continue;
    std::string chain;
    for (std::size_t j = i; j < def_stack_.size(); ++j) chain += def_stack_[j]->name + " -> ";
    chain += def.name;
    throw SourceError(decl ? decl->type_loc : def.loc,
                     "found a recursive use of component " + def.name + " (" + chain +
                         "), expected a finite hierarchy of components");
  }
  auto owned = std::make_unique<Instance>();
  Instance& inst = *owned;
  inst.path = path;
  inst.type = def.name;
  inst.def = &def;
  inst.parent = parent;
  inst.decl = decl;
  inst.loc = decl ? decl->name_loc : def.loc;
  inst.cluster = static_cast<int>(clusters_.size());
  clusters_.push_back({path, def.name, parent ? parent->cluster : -1, inst.loc});
  instances_.push_back(&inst);
  if (parent) parent->children.push_back(std::move(owned));
  else root_ = std::move(owned);

  def_stack_.push_back(&def);
  bind_arguments(inst, decl);
  // Declarations first, sub-components after, so a component's arguments may name any
  // signal, element or variable of the enclosing body.
  for (const Stmt& s : def.body)
    if (!(s.kind == StmtKind::Instance && prog_.components.count(s.type))) declare(inst, s);
  for (const Stmt& s : def.body) {
    if (s.kind != StmtKind::Instance) continue;
    auto it = prog_.components.find(s.type);
    if (it == prog_.components.end()) continue;
    // `Section s[N] (...)`: an array of N instances s[1] ... s[N].
    const int count = s.shape.empty() ? 0 : eval_int(*s.shape[0], inst, "the size of array " + inst.sub(s.name), 1);
    for (int k = s.shape.empty() ? 0 : 1; k <= count; ++k) {
      const std::string name = s.shape.empty() ? s.name : s.name + "[" + std::to_string(k) + "]";
      array_element_ = k;
      array_size_ = count;
      Instance* child = instantiate(*it->second, &inst, &s, inst.sub(name));
      Symbol sym;
      sym.kind = Symbol::Kind::Child;
      sym.loc = s.name_loc;
      sym.child = child;
      declare_symbol(inst, name, std::move(sym));
    }
  }
  def_stack_.pop_back();
  return &inst;
}

void Elaborator::bind_arguments(Instance& inst, const Stmt* decl) {
  const lang::ComponentDef& def = *inst.def;
  const int element = array_element_, elements = array_size_;  // of an array instance
  array_element_ = array_size_ = 0;
  std::map<std::string, const lang::Arg*> given;
  if (decl) {
    std::vector<std::string> accepted;
    for (const Stmt& s : def.body)
      if (s.kind == StmtKind::Parameter || s.kind == StmtKind::Input) accepted.push_back(s.name);
    for (const lang::Arg& a : decl->args) {
      if (a.name.empty())
        throw SourceError(a.loc, "found a positional argument for component " + def.name +
                                    ", expected 'name = value'");
      bool ok = false;
      for (const auto& n : accepted) ok = ok || n == a.name;
      if (!ok)
        throw SourceError(a.loc, "found unknown parameter '" + a.name + "' of component " +
                                    def.name + ", expected " +
                                    (accepted.empty() ? std::string("no arguments")
                                                      : "one of: " + join(accepted)));
      if (!given.emplace(a.name, &a).second)
        throw SourceError(a.loc, "found a second value for '" + a.name + "', expected one");
    }
  }
  for (const Stmt& s : def.body) {
    if (s.kind != StmtKind::Parameter) continue;
    const std::string key = inst.sub(s.name);
    Value v;
    if (auto it = given.find(s.name); it != given.end()) {
      v = eval_const(*it->second->value, *inst.parent, "parameter " + key);
      // An array's argument with one row per element is distributed: s[k] gets row k.
      if (elements > 0 && !v.is_string && v.cols == 1 && v.rows == elements && elements > 1)
        v = Value::scalar(v.e[static_cast<std::size_t>(element - 1)]);
      require_finite(sys_.pool, v, "parameter " + key, lang::first_loc(*it->second->value));
    } else {
      v = eval_const(*s.value, inst, "parameter " + key);
      require_finite(sys_.pool, v, "parameter " + key, lang::first_loc(*s.value));
    }
    if (auto o = opts_.parameter_overrides.find(key); o != opts_.parameter_overrides.end()) {
      if (!v.is_scalar())
        throw SourceError(s.name_loc, "found --set " + key + "=" + number_text(o->second) + " for parameter " + key +
                                         ", which is " + shape_text(v) + ", expected --set only for scalar parameters");
      v = Value::scalar(sys_.pool.constant(o->second));
      used_overrides_.insert(key);
    }
    if (auto o = opts_.parameter_expressions.find(key); o != opts_.parameter_expressions.end()) {
      // Diagnostics point into the option's value: "--set k:1:3: error: found ...".
      const lang::ExprPtr e = lang::parse_expression(o->second, "--set " + key);
      const Value x = eval_const(*e, inst, "--set " + key);
      require_finite(sys_.pool, x, "--set " + key, lang::first_loc(*e));
      if (!x.same_shape(v))
        throw SourceError(lang::first_loc(*e), "found --set " + key + "=" + o->second + ", which is " +
                                                   shape_text(x) + ", expected " + shape_text(v) +
                                                   " like parameter " + key);
      v = x;
      used_overrides_.insert(key);
    }
    sys_.parameters.push_back(key + " = " + value_text(sys_.pool, v));
    Symbol sym;
    sym.kind = Symbol::Kind::Parameter;
    sym.loc = s.name_loc;
    sym.value = std::move(v);
    declare_symbol(inst, s.name, std::move(sym));
  }
  for (const Stmt& s : def.body) {
    if (s.kind != StmtKind::Input) continue;
    if (!inst.parent) {
      declare_model_input(inst, s);
      continue;
    }
    Symbol sym;
    sym.kind = Symbol::Kind::Input;
    sym.loc = s.name_loc;
    sym.stmt = &s;
    if (auto it = given.find(s.name); it != given.end()) {
      sym.bound = it->second->value.get();
      sym.bound_scope = inst.parent;
    } else if (!s.value) {
      throw SourceError(decl->name_loc, "found no value for input '" + s.name + "' of " + inst.path +
                                           " (component " + def.name + "), expected an argument " +
                                           s.name + " = ...");
    }
    declare_symbol(inst, s.name, std::move(sym));
  }
}

void Elaborator::declare(Instance& inst, const Stmt& s) {
  switch (s.kind) {
    case StmtKind::Parameter:
    case StmtKind::Input:
      return;  // bind_arguments
    case StmtKind::Port: {
      if (!inst.parent)
        throw SourceError(s.loc, "found a port in model " + inst.type +
                                    ", expected ports only in components");
      RawNode n;
      n.kind = Kind::Pass;
      n.path = inst.sub(s.name);
      n.name = s.name;
      n.loc = s.name_loc;
      n.stmt = &s;
      n.owner = &inst;
      n.port_of = &inst;
      n.port_out = s.port_out;
      n.slot_class.push_back(new_class());
      n.slot_domain.push_back(new_domain_class());
      if (!s.unit.empty()) {
        const Domain* d = find_domain(s.unit);
        if (!d)
          throw SourceError(s.name_loc, "found unknown domain \"" + s.unit + "\" for port " + n.path +
                                           ", expected one of: " + join(domain_names()));
        set_domain(n.slot_domain[0], d, s.name_loc, "port " + n.path + " is declared " + s.unit);
      }
      if (!s.shape.empty())
        set_dim(n.slot_class[0], eval_int(*s.shape[0], inst, "the dimension of port " + n.path, 1),
                s.shape[0]->loc, "port " + n.path + " is declared");
      const int id = static_cast<int>(nodes_.size());
      nodes_.push_back(std::move(n));
      Symbol sym;
      sym.kind = Symbol::Kind::Port;
      sym.loc = s.name_loc;
      sym.node = id;
      declare_symbol(inst, s.name, std::move(sym));
      inst.ports.push_back(s.name);
      return;
    }
    case StmtKind::Signal: {
      Symbol sym;
      sym.kind = Symbol::Kind::Signal;
      sym.loc = s.name_loc;
      sym.stmt = &s;
      declare_symbol(inst, s.name, std::move(sym));
      return;
    }
    case StmtKind::Variable:
    case StmtKind::State:
      declare_variable(inst, s);
      return;
    case StmtKind::Ipc:
      declare_receives(inst, s);
      return;
    case StmtKind::Hold:
      declare_hold(inst, s);
      return;
    case StmtKind::Discrete:
      declare_discrete(inst, s);
      return;
    case StmtKind::Bond:
      if (!s.name.empty()) declare_named_bond(inst, s);
      return;
    case StmtKind::Instance: {
      if (s.type == "0" || s.type == "1") {
        declare_element(inst, s, s.type == "0" ? Kind::Zero : Kind::One);
        return;
      }
      if (const ElementSpec* spec = find_spec(s.type)) {
        declare_element(inst, s, spec->kind);
        return;
      }
      std::vector<std::string> comps;
      for (const auto& [name, def] : prog_.components) comps.push_back(name);
      throw SourceError(s.type_loc,
                       "found unknown element or component '" + s.type +
                           "', expected Se, Sf, I, C, R, TF, GY, MTF, MGY, 0, 1" +
                           (comps.empty() ? std::string(" or an imported component")
                                          : " or a component (" + join(comps) + ")"));
    }
    default:
      return;  // bonds, equations, outputs, annotations, run: later stages
  }
}

void Elaborator::declare_element(Instance& inst, const Stmt& s, Kind kind) {
  RawNode n;
  n.kind = kind;
  n.path = inst.sub(s.name);
  n.name = s.name;
  n.loc = s.loc;
  n.stmt = &s;
  n.owner = &inst;
  const bool junction = is_junction(kind);
  const std::size_t slots = junction ? 0 : (is_two_port(kind) ? 2 : 1);
  n.slot_edge.assign(slots, -1);
  for (std::size_t i = 0; i < (junction ? 1 : slots); ++i) {
    n.slot_class.push_back(new_class());
    n.slot_domain.push_back(new_domain_class());
  }
  if (!s.shape.empty()) {
    const int d = eval_int(*s.shape[0], inst, "the dimension of " + n.path, 1);
    for (int c : n.slot_class) set_dim(c, d, s.shape[0]->loc, n.path + " is declared");
  }
  // The domain (units) of the bonds: `domain` for the element's (first) port, `domain2`
  // for a two-port's p2 (a TF's p2 shares p1's unless given).
  const Domain* domain2 = nullptr;
  bool has_domain2 = false;
  for (const lang::Arg& a : s.args) {
    if (a.name == "domain") {
      const Domain* d = eval_domain(a, inst, "the domain of " + n.path);
      for (std::size_t i = 0; i < n.slot_domain.size(); ++i) {
        if (i == 1 && (kind == Kind::GY || kind == Kind::MGY)) continue;
        set_domain(n.slot_domain[i], d, a.loc, n.path + " is declared " + d->name);
      }
    } else if (a.name == "domain2" && is_two_port(kind)) {
      domain2 = eval_domain(a, inst, "the domain of " + n.path + ".p2");
      has_domain2 = true;
    }
  }
  if (has_domain2) {
    if (kind == Kind::TF || kind == Kind::MTF) {  // domain2 overrides the shared domain
      const int c = new_domain_class();
      n.slot_domain[1] = c;
    }
    for (const lang::Arg& a : s.args)
      if (a.name == "domain2") set_domain(n.slot_domain[1], domain2, a.loc, n.path + ".p2 is declared " + domain2->name);
  }
  if (junction) {
    for (const lang::Arg& a : s.args)
      if (a.name != "domain")
        throw SourceError(a.loc, "found an argument for junction " + n.path +
                                    ", expected none but domain ('" + s.type + " " + s.name + ";')");
  } else {
    const ElementSpec& spec = *find_spec(s.type);
    for (const lang::Arg& a : s.args) {
      const std::string name = a.name.empty() ? spec.primary : a.name;
      if (name == "domain" || name == "domain2") continue;  // done above
      bool ok = false;
      for (const auto& x : spec.args) ok = ok || x == name;
      if (!ok)
        throw SourceError(a.loc, "found unknown parameter '" + name + "' of " + s.type +
                                    " element " + n.path + ", expected one of: " + join(spec.args));
      ElemArg ea;
      ea.expr = a.value.get();
      ea.loc = a.loc;
      ea.scope = &inst;
      if (!n.args.emplace(name, std::move(ea)).second)
        throw SourceError(a.loc, "found a second value for '" + name + "' of " + n.path +
                                    ", expected one");
    }
    auto count = [&](std::initializer_list<const char*> names) {
      int c = 0;
      for (const char* x : names) c += n.args.count(x) ? 1 : 0;
      return c;
    };
    auto need_one = [&](std::initializer_list<const char*> names, const std::string& what) {
      if (count(names) == 1) return;
      throw SourceError(s.name_loc, std::string(count(names) ? "found more than one of " : "found none of ") +
                                       what + " for " + s.type + " element " + n.path +
                                       ", expected exactly one");
    };
    switch (kind) {
      case Kind::Se: need_one({"e"}, "e (the effort)"); break;
      case Kind::Sf: need_one({"f"}, "f (the flow)"); break;
      case Kind::I:
        need_one({"I", "f"}, "I (inertia) or f (flow as a function of the momentum)");
        if (count({"f0", "p0"}) > 1)
          throw SourceError(s.name_loc, "found both f0 and p0 for " + n.path + ", expected one initial value");
        break;
      case Kind::C: need_one({"C", "k", "e"}, "C (compliance), k (stiffness) or e (effort as a function of the displacement)"); break;
      case Kind::R: need_one({"R", "e", "f"}, "R (resistance), e (effort law) or f (flow law)"); break;
      case Kind::TF: case Kind::MTF: need_one({"m"}, "m (the modulus)"); break;
      case Kind::GY: case Kind::MGY: need_one({"r"}, "r (the modulus)"); break;
      default: break;
    }
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(n));
  Symbol sym;
  sym.kind = Symbol::Kind::Node;
  sym.loc = s.name_loc;
  sym.node = id;
  declare_symbol(inst, s.name, std::move(sym));
}

const Domain* Elaborator::eval_domain(const lang::Arg& a, Instance& scope, const std::string& what) {
  const Value v = eval_const(*a.value, scope, what);
  const Domain* d = v.is_string ? find_domain(v.str) : nullptr;
  if (!d)
    throw SourceError(lang::first_loc(*a.value), "found " + (v.is_string ? "\"" + v.str + "\"" : shape_text(v)) +
                                                    " as " + what + ", expected one of: " + join(domain_names()));
  return d;
}

void Elaborator::declare_variable(Instance& inst, const Stmt& s) {
  const std::string path = inst.sub(s.name);
  int rows = 1, cols = 1;
  bool shaped = !s.shape.empty();
  if (shaped) {
    rows = eval_int(*s.shape[0], inst, "the size of " + path, 1);
    if (s.shape.size() > 1) cols = eval_int(*s.shape[1], inst, "the size of " + path, 1);
  }
  std::vector<double> start;
  if (s.value) {
    const Value v = eval_const(*s.value, inst,
                               std::string(s.kind == StmtKind::State ? "the initial value" : "the start guess") +
                                   " of " + path);
    alg_.require_numeric(v, "the initial value of " + path, lang::first_loc(*s.value));
    if (!shaped) {
      rows = v.rows;
      cols = v.cols;
    } else if (!v.is_scalar() && (v.rows != rows || v.cols != cols)) {
      throw SourceError(lang::first_loc(*s.value), "found " + shape_text(v) + " as the initial value of " + path +
                                         ", expected " + shape_text(rows, cols) + " (or a scalar)");
    }
    require_finite(sys_.pool, v, "the initial value of " + path, lang::first_loc(*s.value));
    start = constant_values(sys_.pool, v);
  }
  const auto ids = new_vars(path, rows, cols, s.unit, start, s.kind == StmtKind::State, s.name_loc);
  Value val = Value::matrix(rows, cols, {});
  for (auto i : ids) val.e.push_back(sys_.pool.var(i));
  Symbol sym;
  sym.kind = Symbol::Kind::Variable;
  sym.loc = s.name_loc;
  sym.stmt = &s;
  sym.value = std::move(val);
  declare_symbol(inst, s.name, std::move(sym));
}

void Elaborator::declare_receives(Instance& inst, const Stmt& s) {
  if (ipc_at_)
    throw SourceError(s.loc, "found a second ipc block, expected one per model",
                     {"first ipc block at " + format_location(*ipc_at_)});
  ipc_at_ = s.loc;
  auto declare = [&](const std::string& name, const SourceLoc& loc, double initial) {
    for (const auto& in : sys_.inputs)
      if (in.name == name) throw SourceError(loc, "found a second receive '" + name + "', expected unique names");
    dae::Input in;
    in.name = name;
    in.where = loc;
    in.initial = initial;
    const auto idx = static_cast<std::uint32_t>(sys_.inputs.size());
    sys_.inputs.push_back(std::move(in));
    Symbol sym;
    sym.kind = Symbol::Kind::Receive;
    sym.loc = loc;
    sym.value = Value::scalar(sys_.pool.input(idx));
    declare_symbol(inst, name, std::move(sym));
  };
  for (const lang::Arg& r : s.receives)
    declare(r.name, r.loc, r.value ? eval_number(*r.value, inst, "the initial value of received " + r.name) : 0.0);
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const lang::Arg& c = s.contacts[i];
    for (std::size_t j = 0; j < i; ++j)
      if (s.contacts[j].name == c.name)
        throw SourceError(c.loc, "found a second receive contact '" + c.name + "', expected unique pair names",
                         {"first at " + format_location(s.contacts[j].loc)});
    // The signals hold 0 until the first reply, as a receive without an initial value.
    for (std::string_view suffix : dae::kContactSignalSuffixes) declare(c.name + std::string(suffix), c.loc, 0.0);
  }
}

// A model's own `input NAME (= START)?;` is an external input: a piecewise-constant
// signal that whoever runs the model sets between steps (an FMU's importer), holding its
// constant start value (0 without one) until then.
void Elaborator::declare_model_input(Instance& inst, const Stmt& s) {
  if (!s.shape.empty())
    throw SourceError(s.name_loc, "found a shape for input " + s.name + " of model " + inst.type +
                                     ", expected a scalar input (one input statement per signal)");
  dae::Input in;
  in.name = s.name;
  in.where = s.name_loc;
  in.external = true;
  if (s.value) in.initial = eval_number(*s.value, inst, "the start value of input " + s.name);
  const auto idx = static_cast<std::uint32_t>(sys_.inputs.size());
  sys_.inputs.push_back(std::move(in));
  Symbol sym;
  sym.kind = Symbol::Kind::ModelInput;
  sym.loc = s.name_loc;
  sym.value = Value::scalar(sys_.pool.input(idx));
  declare_symbol(inst, s.name, std::move(sym));
}

// A held value is a block of inputs (named as variables are: `c.point[2]`) that the
// solver sets from its expression (System::holds, filled by hold_value once the
// expression can be evaluated).
void Elaborator::declare_hold(Instance& inst, const Stmt& s) {
  const std::string path = inst.sub(s.name);
  int rows = 1, cols = 1;
  if (!s.shape.empty()) {
    rows = eval_int(*s.shape[0], inst, "the size of " + path, 1);
    if (s.shape.size() > 1) cols = eval_int(*s.shape[1], inst, "the size of " + path, 1);
  }
  Value val = Value::matrix(rows, cols, {});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      dae::Input in;
      in.name = path;
      if (cols > 1)
        in.name += "[" + std::to_string(r + 1) + "," + std::to_string(c + 1) + "]";
      else if (rows > 1)
        in.name += "[" + std::to_string(r + 1) + "]";
      in.where = s.name_loc;
      const auto idx = static_cast<std::uint32_t>(sys_.inputs.size());
      sys_.inputs.push_back(std::move(in));
      val.e.push_back(sys_.pool.input(idx));
    }
  Symbol sym;
  sym.kind = Symbol::Kind::Hold;
  sym.loc = s.name_loc;
  sym.stmt = &s;
  sym.value = std::move(val);
  declare_symbol(inst, s.name, std::move(sym));
}

}  // namespace bondsim::graph::detail
