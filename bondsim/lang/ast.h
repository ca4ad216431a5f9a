#pragma once
// The syntax tree of a model file: what the parser produces and elaboration (graph/)
// consumes.  It is a faithful picture of the text; names are not resolved here.

#include <memory>
#include <string>
#include <vector>

#include "diagnostics/source_error.h"

namespace bondsim::lang {

enum class ExprKind {
  Number,     // number
  String,     // text
  Name,       // text: an identifier
  Member,     // args[0].text          (a.b)
  Call,       // text(args...)
  Unary,      // op args[0]             (-, not)
  Binary,     // args[0] op args[1]
  Index,      // args[0][args[1], ...]  (1-based; an argument may be a Range)
  Range,      // args[0]:args[1]        (only inside an index)
  Matrix,     // [a, b; c, d]           rows
  Transpose,  // args[0]'
};

enum class BinOp { Add, Sub, Mul, Div, Pow, Lt, Le, Gt, Ge, Eq, Ne, And, Or };
enum class UnOp { Neg, Not };

const char* binop_text(BinOp op);

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  ExprKind kind = ExprKind::Number;
  SourceLoc loc;
  double number = 0.0;
  std::string text;
  BinOp bin = BinOp::Add;
  UnOp un = UnOp::Neg;
  std::vector<ExprPtr> args;
  std::vector<std::vector<ExprPtr>> rows;  // Matrix
  bool row_form = false;                   // Matrix written with ';' (a matrix, not a vector)
};

// Where an expression's text begins (a binary expression's own loc is its operator).
inline const SourceLoc& first_loc(const Expr& e) {
  const Expr* x = &e;
  while ((x->kind == ExprKind::Binary || x->kind == ExprKind::Index || x->kind == ExprKind::Member ||
          x->kind == ExprKind::Transpose || x->kind == ExprKind::Range) &&
         !x->args.empty())
    x = x->args[0].get();
  return x->loc;
}

// `name = value` in an argument list; name is empty for a positional argument.
struct Arg {
  std::string name;
  SourceLoc loc;
  ExprPtr value;
};

// One end of a bond: `j`, `tf.p2`, `link2.w`, a component's own port `p`.
struct BondEnd {
  std::vector<std::string> path;
  std::shared_ptr<Expr> index;  // `s[i].b`: the index of the array element path[0]
  SourceLoc loc;
  std::string text() const;
};

enum class StmtKind {
  Parameter,  // parameter name = value;
  Port,       // port name [dim] in|out;
  Input,      // input name [shape] (= default)?;     a signal input of a component
  Signal,     // signal name = value;
  Hold,       // hold name [shape] = value;   value taken at the start and each exchange
  Variable,   // variable name [shape] (= guess)? "unit"?;
  State,      // state name [shape] = start "unit"?;
  Equation,   // equation lhs = value;
  Output,     // output column = value;
  Bond,       // bond a -> b -> c;
  Annotate,   // annotate kind (field = value, ...);
  Ipc,        // ipc name? (server = "...", interval = x) { send a = v; receive b; }
  Run,        // run (t_end = ..., ...);
  Instance,   // KIND name [dim]? (args)?;   element, junction (0/1) or component
  Discrete,   // discrete name [shape] = start;   changed only by `when` actions
  When,       // when value { body }              body: Reinit and Assign actions
  Reinit,     // reinit(lhs, value);              (in a when) a state set at the event
  Assign,     // name = value;                    (in a when) a discrete variable set
  InitialEquation,  // initial equation lhs = value;  holds at the start only
  Steady,           // initial steady;                every state's derivative 0 at the start
  Invariant,        // invariant lhs = value [given a, ...];  holds along the motion; kept by
                    //   projection, which does not move the given states (args)
  For,              // for name in lhs:value { body }  bonds and equations, once per value
};

struct Stmt {
  StmtKind kind = StmtKind::Instance;
  SourceLoc loc;            // the statement's first token
  std::string name;         // declared name (Instance, Parameter, ...); Annotate: the kind
  SourceLoc name_loc;
  std::string type;         // Instance: element kind, "0"/"1", or a component name
  SourceLoc type_loc;
  std::vector<ExprPtr> shape;  // [n] or [r, c]
  ExprPtr value;            // Parameter/Signal/Output/Equation rhs/Variable guess/State start
  ExprPtr lhs;              // Equation
  std::string unit;         // Variable/State: the unit; Port: the domain
  bool port_out = false;    // Port: reference direction out of the component
  std::vector<Arg> args;    // Instance, Annotate, Ipc, Run
  std::vector<BondEnd> chain;        // Bond: chain[0] -> chain[1] ...
  std::vector<bool> forward;         // Bond: forward[k] is chain[k] -> chain[k+1]
  std::vector<SourceLoc> arrow_locs; // Bond: where each arrow is
  std::vector<Arg> sends;            // Ipc
  std::vector<Arg> receives;         // Ipc (value optional: the initial value)
  std::vector<Arg> contacts;         // Ipc: `receive contact NAME;`, the pair names (no value)
  std::vector<Stmt> body;            // When: its actions
};

struct ComponentDef {
  std::string name;
  SourceLoc loc;
  bool is_model = false;
  std::vector<Stmt> body;
};

struct Import {
  std::string target;  // as written: a name (`mechanics`) or a quoted path
  bool quoted = false;
  SourceLoc loc;
};

struct FileAst {
  std::string path;
  std::vector<Import> imports;
  std::vector<ComponentDef> components;  // the model, if any, is among them (is_model)
};

}  // namespace bondsim::lang
