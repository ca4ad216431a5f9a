// Every elaboration error the front end reports, each with its exact line and column
// and the found/expected text.  (Syntax and import errors: tests/lang.)
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"

namespace {

using bondsim::SourceError;
using bondsim::graph::load_model_text;
using bondsim::graph::LoadOptions;

struct Case {
  const char* name;
  const char* text;
  int line, column;
  const char* fragment;
};

// Positions are 1-based; the texts start on line 1 right after R"(.
const Case kCases[] = {
    {"UnknownElement", R"(model m {
  Sping s (k = 1);
})", 2, 3, "found unknown element or component 'Sping', expected Se, Sf, I, C, R"},
    {"UnknownElementParameter", R"(model m {
  Se s (e = 1);
  R r (res = 2);
  bond s -> r;
})", 3, 8, "found unknown parameter 'res' of R element r, expected one of: R, e, f"},
    {"UnknownComponentParameter", R"(component Body { parameter m = 1; port p; I i (m); bond p -> i; }
model m {
  Se s (e = 1);
  Body b (mass = 2);
  bond s -> b;
})", 4, 11, "found unknown parameter 'mass' of component Body, expected one of: m"},
    {"MissingElementArgument", R"(model m {
  Se s;
})", 2, 6, "found none of e (the effort) for Se element s, expected exactly one"},
    {"TwoConstitutiveLaws", R"(model m {
  C c (C = 1, k = 2);
})", 2, 5, "found more than one of C (compliance), k (stiffness)"},
    {"UnconnectedElement", R"(model m {
  Se s (e = 1);
  1 j;
  TF gear (2);
  bond s -> j -> gear;
})", 4, 3, "found port p2 of TF element gear not connected, expected a bond to it"},
    {"UnconnectedComponentPort", R"(component Body { port a; port b; R r (1); bond a -> r; }
model m {
  Se s (e = 1);
  Body body;
  bond s -> body.a;
})", 4, 8, "found port 'b' of body (component Body) not connected, expected a bond to body.b"},
    {"DoublyConnectedElementPort", R"(model m {
  Se s (e = 1);
  Se s2 (e = 2);
  I mass (1);
  bond s -> mass;
  bond s2 -> mass;
})", 6, 14, "found a second bond at 'mass', expected one bond per port"},
    {"DoublyConnectedComponentPort", R"(component Load { port p; R r (1); bond p -> r; }
model m {
  Se a (e = 1);
  Se b (e = 1);
  Load l;
  bond a -> l.p;
  bond b -> l.p;
})", 7, 13, "found a second bond at 'l.p', expected one bond per port"},
    {"UnconnectedJunction", R"(model m {
  0 j;
})", 2, 3, "found junction j without bonds"},
    {"DimensionMismatch", R"(model m {
  Se g (e = [0, 0, -9.81]);
  R r (R = 1);
  I mass (2);
  1 v;
  bond g -> v;
  bond v -> mass;
  C spring (k = [1, 0; 0, 1]);
  bond v -> spring;
})", 9, 13, "found a bond joining dimension 3 and 2 (at 'spring'), expected equal dimensions at both ends"},
    {"PortDimensionMismatch", R"(component Body { port w[3]; R r (1); bond w -> r; }
model m {
  Se s (e = 1);
  Body b;
  bond s -> b.w;
})", 5, 13, "found a bond joining dimension 1 and 3 (at 'b.w')"},
    {"SourceShapeAgainstBond", R"(model m {
  Se s (e = [1, 2] * sin(t));
  R r (R = eye(3));
  bond s -> r;
})", 2, 9, "found dimension 2 (the effort of Se element s is a 2-vector), expected dimension 3 of the bonds it joins"},
    {"UnknownNameInExpression", R"(model m {
  Se s (e = 10 * vel);
  R r (1);
  bond s -> r;
})", 2, 18, "found unknown name 'vel', expected a parameter, signal, variable, element, port or sub-component of model m"},
    {"UnknownFunction", R"(model m {
  signal x = sine(t);
  output y = x;
})", 2, 14, "found unknown function 'sine', expected a function of the language"},
    {"WrongArgumentCount", R"(model m {
  signal x = cross([1, 0, 0]);
  output y = x[1];
})", 2, 14, "found 1 argument to cross, expected cross(a, b) of two 3-vectors"},
    {"WrongArgumentShape", R"(model m {
  signal x = cross([1, 0], [0, 1]);
  output y = x[1];
})", 2, 20, "found a 2-vector as the first argument of cross, expected a 3-vector"},
    {"MatrixProductShapes", R"(model m {
  parameter A = [1, 2; 3, 4];
  signal x = A * [1, 2, 3] * t;
  output y = x[1];
})", 3, 16, "found a 2x2 matrix times a 3-vector, expected the left operand's column count (2) to equal the right's row count (3)"},
    {"AddShapes", R"(model m {
  signal x = [1, 2, 3] + 1;
  output y = x[1];
})", 2, 24, "found operands a 3-vector and a scalar of '+', expected operands of the same shape"},
    {"ParameterNotConstant", R"(model m {
  parameter k = 2 * t;
})", 2, 21, "found the time t in parameter k, expected a constant expression"},
    {"ParameterDefinedLater", R"(model m {
  parameter c = 2 * k;
  parameter k = 3;
})", 2, 21, "found parameter 'k' before its definition at 3:13, expected parameters to be defined before they are used"},
    {"ParameterInfinite", R"(model m {
  parameter k = 1/0;
})", 2, 17, "found parameter k = inf, expected a finite number"},
    {"ParameterNaNEntry", R"(model m {
  parameter v = [1, 0/0, 3];
})", 2, 17, "found parameter v[2] = nan, expected a finite number"},
    {"ComponentArgumentInfinite", R"(component Load { parameter r = 1; port p; R x (r); bond p -> x; }
model m { Se s (e = 1); Load l (r = -1/0); bond s -> l; })", 2, 37, "found parameter l.r = -inf, expected a finite number"},
    {"StateStartInfinite", R"(model m {
  state x = log(0);
  equation der(x) = -x;
})", 2, 13, "found the initial value of x = -inf, expected a finite number"},
    {"ElementStartInfinite", R"(model m {
  Se s (e = 1);
  C spring (k = 2, q0 = 1/0);
  bond s -> spring;
})", 3, 25, "found the initial displacement q0 of C element spring = inf, expected a finite number"},
    {"ElementParameterNaN", R"(model m {
  Se s (e = 1);
  R r (R = sqrt(-1));
  bond s -> r;
})", 3, 12, "found parameter R of R element r = nan, expected a finite number"},
    {"TFModulusNotConstant", R"(model m {
  Sf s (f = 1);
  TF gear (m = sin(t));
  R r (1);
  bond s -> gear -> r;
})", 3, 20, "found the time t in the modulus of the TF (use MTF for a varying modulus) of gear, expected a constant"},
    {"IndexOutOfRange", R"(model m {
  parameter v = [1, 2, 3];
  output y = v[4] * t;
})", 3, 16, "found vector index 4 into a 3-vector, expected 1..3"},
    {"OutputString", R"(model m {
  output tip_mm = "abc";
})", 2, 19, "found a string for result column tip_mm, expected a number, vector or matrix"},
    {"DuplicateColumn", R"(model m {
  output a = t;
  output a = 2 * t;
})", 3, 10, "found a second result column a, expected unique column names"},
    {"DuplicateName", R"(model m {
  parameter k = 1;
  R k (2);
})", 3, 5, "found a second declaration of 'k', expected one per name in the model"},
    {"ReservedName", R"(model m {
  parameter t = 1;
})", 2, 13, "found 't' as a declared name"},
    {"RecursiveComponent", R"(component A { port p; B b; bond p -> b; }
component B { port p; A a; bond p -> a; }
model m { Se s (e = 1); A top; bond s -> top; })", 2, 23, "found a recursive use of component A (A -> B -> A), expected a finite hierarchy of components"},
    {"SignalCycle", R"(model m {
  signal a = b + 1;
  signal b = 2 * a;
  output y = a;
})", 2, 10, "found signal a defined in terms of itself"},
    {"UnboundInput", R"(component Motor { input u; port p out; Se s (e = u); bond s -> p; }
model m {
  Motor mot;
  R r (1);
  bond mot -> r;
})", 3, 9, "found no value for input 'u' of mot (component Motor), expected an argument u = ..."},
    {"InputShape", R"(component Motor { input u[3]; port p out; Se s (e = u[1]); bond s -> p; }
model m {
  Motor mot (u = 2 * t);
  R r (1);
  bond mot -> r;
})", 3, 18, "found a scalar for input mot.u, expected a 3-vector"},  // at the argument's start
    {"ValueWhereElementNeeded", R"(model m {
  Se s (e = 1);
  R r (1);
  bond s -> r;
  output y = r;
})", 5, 14, "found R element 'r' where a value is expected, expected r.e or .f"},
    {"BadMember", R"(model m {
  Se s (e = 1);
  R r (1);
  bond s -> r;
  output y = r.q;
})", 5, 15, "found member 'q' of R element r, expected e or f"},
    {"JunctionMember", R"(model m {
  Se s (e = 1);
  1 j;
  R r (1);
  bond s -> j -> r;
  output y = j.e;
})", 6, 15, "found member 'e' of 1-junction j, expected f (its common flow)"},
    {"BondToParameter", R"(model m {
  parameter k = 1;
  Se s (e = 1);
  bond s -> k;
})", 4, 13, "found 'k', which is not an element, junction or port, in a bond"},
    {"BondToUnknown", R"(model m {
  Se s (e = 1);
  bond s -> nothing;
})", 3, 13, "found unknown name 'nothing' in a bond, expected an element, junction or port of model m"},
    {"BondToUnknownPort", R"(component Load { port p; R r (1); bond p -> r; }
model m {
  Se s (e = 1);
  Load l;
  bond s -> l.q;
})", 5, 13, "found unknown port 'q' of l (component Load), expected one of: p"},
    {"BondToAmbiguousInstance", R"(component Two { port a; port b; R r (1); bond a -> r; 0 j; bond b -> j; }
model m {
  Se s (e = 1);
  Two x;
  bond s -> x;
})", 5, 13, "found instance 'x' of component Two with 2 ports, expected 'x.PORT'"},
    {"TwoPortBadPortName", R"(model m {
  Se s (e = 1);
  TF t1 (2);
  R r (1);
  bond s -> t1.p3;
  bond t1 -> r;
})", 5, 13, "found port 'p3' of TF element t1, expected p1 or p2"},
    {"PortInModel", R"(model m {
  port p;
})", 2, 3, "found a port in model m, expected ports only in components"},
    {"RunInComponent", R"(component C1 { port p; R r (1); bond p -> r; run (t_end = 1); }
model m { Se s (e = 1); C1 c; bond s -> c; })", 1, 46, "found run settings in component C1, expected them only in the model"},
    {"BadRunSetting", R"(model m {
  run (t_stop = 1);
})", 2, 8, "found unknown run setting 't_stop', expected one of: t_end, output_interval, rtol, atol, max_step"},
    {"NegativeRunSetting", R"(model m {
  run (rtol = -1);
})", 2, 15, "expected a positive number"},
    {"TwoIpcBlocks", R"(model m {
  ipc { send a = t; }
  ipc { send b = t; }
})", 3, 3, "found a second ipc block, expected one per model"},
    {"IpcServerNotString", R"(model m {
  ipc (server = 5) { send a = t; }
})", 2, 17, "found a scalar as the ipc server, expected a string"},
    {"EquationShapes", R"(model m {
  variable x[3];
  equation x = 1;
})", 3, 3, "found an equation between a 3-vector and a scalar"},
    {"ImpossibleEquation", R"(model m {
  equation 1 = 2;
})", 2, 3, "found an equation that can never hold"},
    {"DerOfDer", R"(model m {
  state x = 0;
  equation der(der(x)) = 1;
})", 3, 16, "found der() of an expression that already contains der()"},
    {"StateInitialNotConstant", R"(model m {
  state x = t;
})", 2, 13, "found the time t in the initial value of x, expected a constant"},
    {"NonSquareInertia", R"(model m {
  Se s (e = 1);
  I mass (I = [1, 2, 3]);
  bond s -> mass;
})", 3, 11, "found a 3-vector as parameter I of I element mass, expected a scalar or a square matrix"},
    {"F0WithModulatedInertia", R"(model m {
  Se s (e = 1);
  I mass (I = 1 + t, f0 = 1);
  bond s -> mass;
})", 3, 22, "found f0 for mass, whose inertia is not constant, expected p0"},
    {"PositionalComponentArgument", R"(component Load { parameter r = 1; port p; R x (r); bond p -> x; }
model m { Se s (e = 1); Load l (2); bond s -> l; })", 2, 33, "found a positional argument for component Load, expected 'name = value'"},
    {"WholeArrayInABond", R"(component Load { port p; R r (1); bond p -> r; }
model m { Se s (e = 1); Load l [3]; bond s -> l; })", 2, 47, "found array 'l' in a bond, expected one of its elements, l[k]"},
    {"StringInArithmetic", R"(model m {
  parameter p = "Body0";
  output y = p * t;
})", 3, 16, "found a string as left operand of '*', expected a number, vector or matrix"},
};

class ElaborationError : public ::testing::TestWithParam<Case> {};

TEST_P(ElaborationError, ReportsLineColumnAndText) {
  const Case& c = GetParam();
  try {
    load_model_text(c.text, "err.bgm", {});
    FAIL() << "no error for " << c.name;
  } catch (const SourceError& e) {
    const std::string w = e.what();
    EXPECT_EQ(e.where().file, "err.bgm") << w;
    EXPECT_EQ(e.where().line, c.line) << w;
    EXPECT_EQ(e.where().column, c.column) << w;
    EXPECT_NE(w.find(c.fragment), std::string::npos) << w;
    const std::string prefix = "err.bgm:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": error: found ";
    EXPECT_EQ(w.rfind(prefix, 0), 0u) << w;
  }
}

INSTANTIATE_TEST_SUITE_P(All, ElaborationError, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(ElaborationErrors, SetOfAnUnknownParameter) {
  LoadOptions opt;
  opt.parameter_overrides["kk"] = 1;
  try {
    load_model_text("model m { parameter k = 1; }", "err.bgm", opt);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("found --set kk, which names no parameter of the model, expected one of: k"),
              std::string::npos)
        << e.what();
  }
}

TEST(ElaborationErrors, SetOfAVectorParameter) {
  LoadOptions opt;
  opt.parameter_overrides["g"] = 1;
  try {
    load_model_text("model m {\n  parameter g = [0, 0, -9.81];\n}", "err.bgm", opt);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(std::string(e.what()),
              "err.bgm:2:13: error: found --set g=1 for parameter g, which is a 3-vector, expected --set only for "
              "scalar parameters");
  }
}

TEST(ElaborationErrors, DimensionNotesNameBothSources) {
  try {
    load_model_text(R"(model m {
  Se g (e = [0, 0, -9.81]);
  C spring (k = [1, 0; 0, 1]);
  bond g -> spring;
})", "err.bgm", {});
    FAIL();
  } catch (const SourceError& e) {
    ASSERT_EQ(e.notes().size(), 2u) << e.what();
    EXPECT_NE(e.notes()[0].find("the effort of Se element g is a 3-vector with dimension 3 at err.bgm:2:9"),
              std::string::npos) << e.what();
    EXPECT_NE(e.notes()[1].find("parameter k of C element spring is a 2x2 matrix with dimension 2 at err.bgm:3:13"),
              std::string::npos) << e.what();
  }
}

}  // namespace
