#pragma once
// The flat equation system: what the front end (graph/) hands to the back end
// (dae/ analysis, solve/).  It is the constant "model" of a run; the solver keeps its
// mutable state elsewhere (MuJoCo's mjModel/mjData split).
//
// Every unknown is a scalar.  Every equation is a residual expression that is zero on
// a solution: F_i(t, y, y', u) = 0, with y' appearing through Op::Der leaves and u the
// external inputs.  No causality is assigned; which unknowns are states and which are
// algebraic follows from where Der leaves occur after index reduction.

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bondsim/dae/expr.h"
#include "diagnostics/source_error.h"

namespace bondsim::dae {

struct Variable {
  std::string name;           // hierarchical path, e.g. "robot.link2.omega[1]"
  std::string unit;           // SI unit text, e.g. "rad/s"; may be empty
  double start = 0.0;         // initial value (a guess unless start_fixed)
  bool start_fixed = false;   // the model gave this initial value: initialisation keeps it
  SourceLoc where;
  SourceLoc start_where;      // where that initial value was written (f0 = ..., q0 = ...),
                              // for warnings about it; empty: `where`
};

struct Equation {
  ExprId residual = 0;
  std::string origin;         // element path and role, e.g. "robot.link2 (I: momentum)"
  SourceLoc where;
};

// A result column: `column` carries its unit in the name (`tip_x_mm`, `q1_rad`).
struct Output {
  std::string column;
  ExprId value = 0;
  SourceLoc where;
};

// A value set from outside the solver between steps (e.g. received over IPC).
// Equations that use it see a piecewise-constant signal.
struct Input {
  std::string name;           // e.g. "Point1_x_mm"
  double initial = 0.0;
  SourceLoc where;
  // A model-level `input NAME;`: set by whoever runs the model (an FMU's importer), not
  // by the ipc block or a held value.
  bool external = false;
};

// A held value (`hold NAME = EXPR;`): the input `input` takes the value of `value` at the
// start and right after every answered exchange, and is constant in between.  The
// equations see the input as piecewise constant, like a received signal.
struct Hold {
  std::uint32_t input = 0;    // index into System::inputs
  ExprId value = 0;
  SourceLoc where;
};

// `when CONDITION { ... }`: where CONDITION turns from false to true at an event (a root
// of one of its relations), every action's value is taken at the point of the event,
// before any is applied; then each one sets its target and the solver restarts there.
struct WhenAction {
  bool reinit = true;         // reinit(x, v): `target` is the state's Var leaf (its model
                              // expression); otherwise `input` is a discrete variable
  ExprId target = 0;
  std::uint32_t input = 0;
  ExprId value = 0;
  SourceLoc where;
};

struct When {
  ExprId condition = 0;       // a logical expression of relations
  std::vector<WhenAction> actions;
  SourceLoc where;
};

// The model's IPC component (the paper's ring), if it has one.
struct IpcSpec {
  struct Send {
    std::string name;         // with unit suffix, e.g. "q1_rad"
    ExprId value = 0;
  };
  std::vector<Send> sends;
  std::vector<std::uint32_t> receives;  // indices into System::inputs, in protocol order
  // Contact pairs asked for (`receive contact NAME;`), in order; their signals
  // (contact_signals.h) are among `receives`.
  std::vector<std::string> contacts;
  double interval = 0.0;      // exchange interval, s (0: every output interval)
  std::string server;         // "" = this computer over named pipes; "HOST:PORT" = TCP
  SourceLoc where;
};

// Structured facts a component declares about itself for tools (e.g. `bondsim info`
// lists rigid-body annotations: mass, centre of mass, inertia).
struct Annotation {
  struct Matrix {
    int rows = 0, cols = 0;
    std::vector<double> values;  // row-major
  };
  using Value = std::variant<double, std::string, Matrix>;
  std::string kind;              // e.g. "rigid_body"
  std::string path;              // instance path, e.g. "robot.link2"
  std::map<std::string, Value> fields;
  SourceLoc where;
};

// Run settings the model file gives as its defaults; the command line overrides them.
struct RunDefaults {
  std::optional<double> t_end, output_interval, rtol, atol, max_step;
};

struct System {
  std::string name;              // model name
  ExprPool pool;
  std::vector<Variable> vars;
  std::vector<Equation> eqs;
  std::vector<Output> outputs;
  std::vector<Input> inputs;
  std::vector<Hold> holds;
  std::vector<When> whens;       // event actions; discrete variables are among the inputs
  // Conditions at the start only (`initial equation`); each frees the fixed start values
  // of the states it reads.  steady_start: every state's derivative is 0 at the start.
  std::vector<Equation> initial_equations;
  std::optional<SourceLoc> steady_start;
  // Relations among the states that the equations keep along every motion (a joint's
  // position level, a rotation matrix's orthonormality) but that the integration lets
  // drift: `invariant`.  Not integrated; the solver projects the states onto them.
  std::vector<Equation> invariants;
  // The unknowns an invariant's `given` names: the projection does not move them.
  struct HeldState {
    std::uint32_t var = 0;
    SourceLoc where;
  };
  std::vector<HeldState> held_states;
  std::vector<Annotation> annotations;
  std::optional<IpcSpec> ipc;
  RunDefaults defaults;
  std::vector<std::string> parameters;  // "path = value" lines, for `bondsim check`
};

}  // namespace bondsim::dae
