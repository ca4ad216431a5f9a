#pragma once
// Elaboration, internal to graph/: syntax tree -> instances -> bond graph -> System.
// Stages, in order (load_model.cpp runs them):
//   1. instantiate (instantiate.cpp): component instances, parameters (constants),
//      elements, junctions, ports, declared variables; constant element arguments.
//   2. connect (connect.cpp): bond statements -> edges; bonds crossing component ports
//      are merged; bond dimensions are inferred (union-find) and checked.
//   3. element arguments that are not constant (Se of t, MTF of a state, ...) are
//      evaluated once dimensions allow it; unknown dimensions default to 1.
//   4. equations (equations.cpp): constitutive relations, junction balances, model
//      equations, outputs, annotations, ipc, run defaults.
// Expressions are evaluated by evaluate.cpp against an instance's scope.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bondsim/dae/derivative.h"
#include "bondsim/dae/system.h"
#include "bondsim/graph/bond_graph.h"
#include "bondsim/graph/csv_data.h"
#include "bondsim/graph/domains.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/graph/value.h"
#include "bondsim/lang/program.h"

namespace bondsim::graph::detail {

using lang::Expr;
using lang::Stmt;

// Raw node kinds: the element kinds, the junctions, and Pass, a component's port.
enum class Kind { Se, Sf, I, C, R, TF, GY, MTF, MGY, Zero, One, Pass };
const char* kind_name(Kind k);
bool is_junction(Kind k);
bool is_two_port(Kind k);

// Thrown by evaluation in constant mode when an expression is not a constant; callers
// turn it into a located SourceError or defer the expression.
struct NotConstant {
  SourceLoc loc;
  std::string what;  // "time t", "signal x", ...
};
// Thrown in stage 3 when a value needs a bond whose dimension is not yet known.
struct NotYet {};

enum class Stage { Structure, Dims, Final };

struct Instance;

struct Attach {
  int node = -1;
  int slot = -1;        // element slot or junction slot; 0 for Pass
  bool inner = false;   // Pass only: attached from inside the component
  SourceLoc loc;
  std::string text;     // as written, for messages
};

struct Edge {
  Attach tail, head;    // power flows tail -> head
  SourceLoc loc;
  int dim_class = -1;
  int domain_class = -1;
  int bond = -1;        // merged bond
  int sign = 1;         // this segment's flow = sign * merged bond's flow
};

struct ElemArg {
  const Expr* expr = nullptr;
  SourceLoc loc;
  Instance* scope = nullptr;
  std::optional<Value> value;
};

struct RawNode {
  Kind kind = Kind::Zero;
  std::string path, name;
  SourceLoc loc;
  const Stmt* stmt = nullptr;
  Instance* owner = nullptr;         // the instance whose body declares it
  std::vector<int> slot_edge;        // edge per slot (-1: unconnected)
  std::vector<int> slot_class;       // dimension class per slot
  std::vector<int> slot_domain;      // domain class per slot (junctions, ports: one)
  std::vector<int> slot_bond;        // merged bond per slot
  std::vector<int> slot_sigma;       // +1: positive bond power enters the node here
  std::map<std::string, ElemArg> args;
  // Pass (a component port):
  Instance* port_of = nullptr;       // the component instance that has the port
  bool port_out = false;             // reference direction out of the component
  int outer_edge = -1, inner_edge = -1;
  int bond = -1, sigma = 1;          // merged bond, power into the component = sigma*e.f
  // State created for C (q) or nonlinear I (p): first variable index, -1 if none yet.
  int state = -1;
  int graph_node = -1, graph_port = -1;
};

struct NetBond {
  int a_node = -1, a_slot = -1, a_sigma = 1;  // a: where the walk started
  int b_node = -1, b_slot = -1, b_sigma = 1;
  int dim_class = -1;
  int domain_class = -1;
  SourceLoc loc;
  std::string name;
  std::vector<std::uint32_t> e, f;
  bool vars = false;
};

struct Symbol {
  enum class Kind { Parameter, Node, Child, Port, Input, Signal, Variable, Receive, Hold, Bond, ModelInput };
  Kind kind = Kind::Parameter;
  SourceLoc loc;
  Value value;                       // Parameter, Variable, Receive, Hold
  int node = -1;                     // Node, Port; Bond: the edge (-1 before connect)
  Instance* child = nullptr;         // Child
  const Stmt* stmt = nullptr;        // Signal, Input (declaration), Variable, Hold
  const Expr* bound = nullptr;       // Input: the argument bound at instantiation
  Instance* bound_scope = nullptr;
  std::optional<Value> memo;         // Signal / Input
  bool busy = false;
};

struct Instance {
  std::string path;                  // "" for the model
  std::string type;                  // component name
  const lang::ComponentDef* def = nullptr;
  Instance* parent = nullptr;
  SourceLoc loc;                     // the instance statement (the model's name for the root)
  const Stmt* decl = nullptr;        // the instance statement (nullptr for the model)
  int cluster = 0;
  std::map<std::string, Symbol> symbols;
  std::vector<std::string> ports;    // port names in declaration order
  std::vector<std::unique_ptr<Instance>> children;
  std::string sub(const std::string& name) const { return path.empty() ? name : path + "." + name; }
};

// A reference to something named in an expression or a bond.
struct Ref {
  enum class Kind { Value, Instance, Node, Slot, Port, Bond };
  Kind kind = Kind::Value;
  Value value;
  Instance* inst = nullptr;
  int node = -1, slot = -1;
  std::string text;                  // as written
};

class FunctionCall;  // functions.cpp: one call of a language function

class Elaborator {
 public:
  Elaborator(const lang::Program& prog, const std::filesystem::path& model_file,
             const LoadOptions& opts);
  LoadedModel run();

  // --- evaluate.cpp ---
  Value eval(const Expr& e, Instance& scope);
  // Evaluates in constant mode; NotConstant becomes an error naming `what`.
  Value eval_const(const Expr& e, Instance& scope, const std::string& what);
  int eval_int(const Expr& e, Instance& scope, const std::string& what, int min_value);
  double eval_number(const Expr& e, Instance& scope, const std::string& what);

 private:
  // instantiate.cpp
  Instance* instantiate(const lang::ComponentDef& def, Instance* parent, const Stmt* decl,
                        const std::string& path);
  void bind_arguments(Instance& inst, const Stmt* decl);
  void declare(Instance& inst, const Stmt& s);
  void declare_symbol(Instance& inst, const std::string& name, Symbol sym);
  void declare_element(Instance& inst, const Stmt& s, Kind kind);
  void declare_variable(Instance& inst, const Stmt& s);
  void declare_receives(Instance& inst, const Stmt& s);
  void declare_hold(Instance& inst, const Stmt& s);
  void declare_model_input(Instance& inst, const Stmt& s);
  void hold_value(Instance& inst, const Stmt& s);
  void constant_element_args(RawNode& n);
  void apply_arg_dims(int node, const std::string& arg, const Value& v);
  std::vector<std::uint32_t> new_vars(const std::string& name, int rows, int cols,
                                      const std::string& unit, const std::vector<double>& start,
                                      bool fixed, const SourceLoc& loc);

  // connect.cpp
  void connect_all(Instance& inst);
  void connect(Instance& inst, const Stmt& s);
  Attach resolve_end(Instance& inst, const lang::BondEnd& end, bool is_tail);
  void attach(int edge, const Attach& a, bool is_tail);
  void check_connected();
  void merge_bonds();
  int new_class();
  int find(int c);
  void set_dim(int c, int dim, const SourceLoc& loc, const std::string& why);
  void unify(int a, int b, const SourceLoc& loc, const std::string& where);
  int dim_of(int c) { return dims_[static_cast<std::size_t>(find(c))]; }
  void default_dims();
  int new_domain_class();
  int domain_root(int c);
  void set_domain(int c, const Domain* d, const SourceLoc& loc, const std::string& why);
  void unify_domains(int a, int b, const SourceLoc& loc, const std::string& where);
  const Domain* domain_of(int c) { return domain_[static_cast<std::size_t>(domain_root(c))]; }
  const Domain* eval_domain(const lang::Arg& a, Instance& scope, const std::string& what);

  // evaluate.cpp
  Ref lookup(Instance& scope, const std::string& name, const SourceLoc& loc);
  Ref resolve(const Expr& e, Instance& scope);
  Ref member(const Ref& r, const std::string& field, const SourceLoc& loc);
  Value to_value(const Ref& r, const SourceLoc& loc);
  Value eval_call(const Expr& e, Instance& scope);
  Value eval_index(const Expr& e, Instance& scope);
  Value eval_matrix(const Expr& e, Instance& scope);
  Value eval_signal(Instance& scope, Symbol& sym, const std::string& name);
  Value eval_input(Instance& scope, Symbol& sym, const std::string& name);
  Value integral(const Expr& call, Instance& scope);
  Value registry_call(const Expr& e, Instance& scope);
  // tables.cpp
  Value table_call(const Expr& e, Instance& scope);
  // named_bonds.cpp
  void declare_named_bond(Instance& inst, const Stmt& s);
  Value named_bond_value(int edge, const std::string& field, const std::string& text, const SourceLoc& loc);
  // arrays.cpp
  // Runs `body` once per value of the loop variable of `for` statement s, bound in inst.
  void for_each_index(Instance& inst, const Stmt& s, const std::function<void(const Stmt&)>& body);
  std::string array_element(Instance& inst, const std::string& name, const Expr& index);
  // when.cpp
  void declare_discrete(Instance& inst, const Stmt& s);
  void when_block(Instance& inst, const Stmt& s);
  void initial_statement(Instance& inst, const Stmt& s);
  void invariant_statement(Instance& inst, const Stmt& s);

 public:
  // equations.cpp (public for the element-equation helpers)
  Value port_e(int node, int slot);
  Value port_f(int node, int slot);
  Value pass_e(int node);
  Value pass_f(int node);
  Value state_of(int node);
  Value arg(const RawNode& n, const std::string& name) const;
  bool has_arg(const RawNode& n, const std::string& name) const;

 private:
  void ensure_bond_vars(NetBond& b);
  void evaluate_element_args();
  bool try_element_args(RawNode& n);
  void ensure_args(int node);
  void name_bonds();
  void element_equations(RawNode& n);
  void junction_equations(RawNode& n);
  void statement_equations(Instance& inst);
  void add_residuals(const Value& r, const std::string& origin, const SourceLoc& loc);
  void add_equation(const Value& lhs, const Value& rhs, const std::string& origin,
                    const SourceLoc& loc);
  void run_defaults(Instance& inst, const Stmt& s);
  void ipc_block(Instance& inst, const Stmt& s);
  void annotation(Instance& inst, const Stmt& s);
  void build_graph(BondGraph& g);
  Value square_param(const RawNode& n, const std::string& name, int dim);
  void check_vector_arg(const RawNode& n, const std::string& name, const Value& v, int dim);

  friend class ConstGuard;
  friend class FunctionCall;

  const lang::Program& prog_;
  std::filesystem::path model_file_;
  const LoadOptions& opts_;
  std::set<std::string> used_overrides_;

  dae::System sys_;
  Algebra alg_;
  dae::Differentiator ddt_;  // der() of expressions (dae::model_time_derivative)
  std::unique_ptr<Instance> root_;
  std::vector<Instance*> instances_;   // every instance, pre-order
  std::vector<const lang::ComponentDef*> def_stack_;
  std::vector<RawNode> nodes_;
  std::vector<Edge> edges_;
  std::vector<NetBond> bonds_;
  std::vector<int> uf_, dims_;
  std::vector<std::string> dim_why_;
  std::vector<int> duf_;
  std::vector<const Domain*> domain_;
  std::vector<std::string> domain_why_;
  std::vector<Cluster> clusters_;
  std::map<std::pair<const Expr*, const Instance*>, Value> integrals_;
  std::set<std::string> columns_;
  Stage stage_ = Stage::Structure;
  bool const_mode_ = false;
  std::map<const Expr*, std::string> integral_names_;  // signal = integral(...): its path
  std::vector<bool> args_busy_;                         // element arguments being evaluated
  std::optional<SourceLoc> ipc_at_;
  std::optional<SourceLoc> run_at_;
  std::map<std::string, std::shared_ptr<const CsvData>> csv_files_;  // by resolved path
  std::map<std::string, std::uint32_t> tables_;  // file, columns, method -> pool table
  int array_element_ = 0, array_size_ = 0;       // the instance bind_arguments is binding
};

// Sets constant mode for its lifetime.
class ConstGuard {
 public:
  ConstGuard(Elaborator& e, bool on) : e_(e), saved_(e.const_mode_) { e.const_mode_ = on; }
  ~ConstGuard() { e_.const_mode_ = saved_; }
  ConstGuard(const ConstGuard&) = delete;
  ConstGuard& operator=(const ConstGuard&) = delete;

 private:
  Elaborator& e_;
  bool saved_;
};

std::string element_name(std::size_t i, int rows, int cols);  // "[2]" or "[1,3]"; "" for a scalar

}  // namespace bondsim::graph::detail
