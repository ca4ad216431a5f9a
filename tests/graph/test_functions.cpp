// The language's functions and operators, built symbolically on variables and then
// evaluated at random values, against Eigen (an independent implementation of the same
// linear algebra) and the C++ library.  Tolerance 1e-12 relative: the expansions are a
// few dozen flops on O(1) numbers (inv and det of a well-conditioned 3x3: 1e-10).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "diagnostics/source_error.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::testing::output_at;
using bondsim::testing::Point;

struct Fixture {
  bondsim::graph::LoadedModel lm;
  Point p;
  double out(const std::string& c) const { return output_at(lm.system, c, p); }
};

// A model with variables a[3], b[3], M[3,3] and the given outputs, at random values.
Fixture make(const std::string& outputs, unsigned seed, Eigen::Vector3d& a, Eigen::Vector3d& b, Eigen::Matrix3d& M) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  a = Eigen::Vector3d(u(gen), u(gen), u(gen));
  b = Eigen::Vector3d(u(gen), u(gen), u(gen));
  M = Eigen::Matrix3d::Identity() * 2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) += 0.5 * u(gen);
  Fixture f{load_model_text("model m {\n variable a[3];\n variable b[3];\n variable M[3, 3];\n" + outputs + "}\n",
                            "f.bgm", {}),
            {}};
  for (int i = 0; i < 3; ++i) {
    f.p.y["a[" + std::to_string(i + 1) + "]"] = a[i];
    f.p.y["b[" + std::to_string(i + 1) + "]"] = b[i];
    for (int j = 0; j < 3; ++j)
      f.p.y["M[" + std::to_string(i + 1) + "," + std::to_string(j + 1) + "]"] = M(i, j);
  }
  return f;
}

std::string vec_outputs(const std::string& prefix, const std::string& expr, int n) {
  std::string s;
  for (int i = 1; i <= n; ++i)
    s += " output " + prefix + std::to_string(i) + " = (" + expr + ")[" + std::to_string(i) + "];\n";
  return s;
}

std::string mat_outputs(const std::string& prefix, const std::string& expr) {
  std::string s;
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j)
      s += " output " + prefix + std::to_string(i) + std::to_string(j) + " = (" + expr + ")[" +
           std::to_string(i) + ", " + std::to_string(j) + "];\n";
  return s;
}

TEST(Functions, VectorAlgebraAgainstEigen) {
  Eigen::Vector3d a, b;
  Eigen::Matrix3d M;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto f = make(vec_outputs("c", "cross(a, b)", 3) + vec_outputs("s", "skew(a) * b", 3) +
                            vec_outputs("mv", "M * a", 3) + vec_outputs("mt", "M' * a", 3) +
                            vec_outputs("tr", "transpose(M) * b - 2 * a", 3) +
                            " output d = dot(a, b);\n output n = norm(a);\n output tra = trace(M);\n",
                        seed, a, b, M);
    const Eigen::Vector3d c = a.cross(b), mv = M * a, mt = M.transpose() * a, tr = M.transpose() * b - 2 * a;
    for (int i = 0; i < 3; ++i) {
      const std::string k = std::to_string(i + 1);
      EXPECT_NEAR(f.out("c" + k), c[i], 1e-12);
      EXPECT_NEAR(f.out("s" + k), c[i], 1e-12);
      EXPECT_NEAR(f.out("mv" + k), mv[i], 1e-12);
      EXPECT_NEAR(f.out("mt" + k), mt[i], 1e-12);
      EXPECT_NEAR(f.out("tr" + k), tr[i], 1e-12);
    }
    EXPECT_NEAR(f.out("d"), a.dot(b), 1e-12);
    EXPECT_NEAR(f.out("n"), a.norm(), 1e-12);
    EXPECT_NEAR(f.out("tra"), M.trace(), 1e-12);
  }
}

TEST(Functions, InverseDeterminantAndProductsAgainstEigen) {
  Eigen::Vector3d a, b;
  Eigen::Matrix3d M;
  for (unsigned seed = 11; seed <= 15; ++seed) {
    const auto f = make(mat_outputs("i", "inv(M)") + mat_outputs("p", "M * M'") +
                            " output det3 = det(M);\n output det2 = det(M[1:2, 2:3]);\n",
                        seed, a, b, M);
    const Eigen::Matrix3d inv = M.inverse(), pp = M * M.transpose();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const std::string k = std::to_string(i + 1) + std::to_string(j + 1);
        EXPECT_NEAR(f.out("i" + k), inv(i, j), 1e-10);
        EXPECT_NEAR(f.out("p" + k), pp(i, j), 1e-12);
      }
    EXPECT_NEAR(f.out("det3"), M.determinant(), 1e-10);
    const double det2 = M.block<2, 2>(0, 1).determinant();
    EXPECT_NEAR(f.out("det2"), det2, 1e-12);
  }
}

TEST(Functions, RotationsAgainstEigenAngleAxis) {
  Eigen::Vector3d a, b;
  Eigen::Matrix3d M;
  const auto f = make(mat_outputs("x", "rotx(a[1])") + mat_outputs("y", "roty(a[2])") +
                          mat_outputs("z", "rotz(a[3])"),
                      21, a, b, M);
  const Eigen::Matrix3d X = Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Y = Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Z = Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::string k = std::to_string(i + 1) + std::to_string(j + 1);
      EXPECT_NEAR(f.out("x" + k), X(i, j), 1e-14);
      EXPECT_NEAR(f.out("y" + k), Y(i, j), 1e-14);
      EXPECT_NEAR(f.out("z" + k), Z(i, j), 1e-14);
    }
}

TEST(Functions, BuildingAndSlicing) {
  Eigen::Vector3d a, b;
  Eigen::Matrix3d M;
  const auto f = make(R"(
 signal H = hcat(a, b);                 // 3x2
 signal V = vcat(a, b);                 // 6x1
 signal D = diag(a);
 signal E = eye(3) * 2 + zeros(3, 3) + diag(1, 2, 3) - ones(3, 3);
 output h32 = H[3, 2];
 output hrows = rows(H) * 10 + cols(H);
 output v5 = V[5];
 output v46 = dot(V[4:6], b);
 output d22 = D[2, 2];
 output d12 = D[1, 2];
 output e11 = E[1, 1];
 output e23 = E[2, 3];
 output row2 = M[2, 1:3] * a;           // a 1x3 row times a 3-vector
 output col3 = dot(M[1:3, 3], a);
 output lit = [1, 2; 3, 4][2, 1] + [5, 6, 7][3] + [8; 9][2] + [1, 2, 3;][1, 3];
 output tq = (a' * b);
 output el = sqrt(abs(a[1])) + exp(a[2]) + log(2 + a[3]) + tan(a[1]) + asin(a[2] / 2) + acos(a[3] / 2)
             + atan(a[1]) + sinh(a[2]) + cosh(a[3]) + tanh(a[1]) + sign(a[2]) + atan2(a[1], a[2])
             + min(a[1], a[2]) + max(a[1], a[2]) + a[3]^3 + 2^-1;
)",
                      31, a, b, M);
  EXPECT_DOUBLE_EQ(f.out("h32"), b[2]);
  EXPECT_DOUBLE_EQ(f.out("hrows"), 32);
  EXPECT_DOUBLE_EQ(f.out("v5"), b[1]);
  EXPECT_NEAR(f.out("v46"), b.dot(b), 1e-14);
  EXPECT_DOUBLE_EQ(f.out("d22"), a[1]);
  EXPECT_DOUBLE_EQ(f.out("d12"), 0);
  EXPECT_DOUBLE_EQ(f.out("e11"), 2);
  EXPECT_DOUBLE_EQ(f.out("e23"), -1);
  EXPECT_NEAR(f.out("row2"), M.row(1).dot(a), 1e-14);
  EXPECT_NEAR(f.out("col3"), M.col(2).dot(a), 1e-14);
  EXPECT_DOUBLE_EQ(f.out("lit"), 3 + 7 + 9 + 3);
  EXPECT_NEAR(f.out("tq"), a.dot(b), 1e-14);
  const double el = std::sqrt(std::fabs(a[0])) + std::exp(a[1]) + std::log(2 + a[2]) + std::tan(a[0]) +
                    std::asin(a[1] / 2) + std::acos(a[2] / 2) + std::atan(a[0]) + std::sinh(a[1]) +
                    std::cosh(a[2]) + std::tanh(a[0]) + (a[1] > 0 ? 1.0 : -1.0) + std::atan2(a[0], a[1]) +
                    std::min(a[0], a[1]) + std::max(a[0], a[1]) + std::pow(a[2], 3) + 0.5;
  EXPECT_NEAR(f.out("el"), el, 1e-12);
}

TEST(Functions, RelationsLogicAndIf) {
  const auto lm = load_model_text(R"(
model m {
  variable x;
  variable y;
  output lt = if(x < y, 1, 2);
  output eq = if(x == y, 10, 20);
  output ne = if(x != y, 10, 20);
  output lg = if(x > 0 and not (y < 0) or x == 5, [1, 2], [3, 4])[2];
}
)", "f.bgm", {});
  auto at = [&](double x, double y, const std::string& c) {
    Point p;
    p.y = {{"x", x}, {"y", y}};
    return output_at(lm.system, c, p);
  };
  EXPECT_EQ(at(1, 2, "lt"), 1);
  EXPECT_EQ(at(2, 1, "lt"), 2);
  EXPECT_EQ(at(2, 2, "eq"), 10);
  EXPECT_EQ(at(2, 2.5, "eq"), 20);
  EXPECT_EQ(at(2, 2, "ne"), 20);
  EXPECT_EQ(at(2, 3, "ne"), 10);
  EXPECT_EQ(at(1, 1, "lg"), 2);
  EXPECT_EQ(at(1, -1, "lg"), 4);
  EXPECT_EQ(at(5, -1, "lg"), 2);
  EXPECT_EQ(at(-1, 1, "lg"), 4);
}

TEST(Functions, ConstantsFoldAtElaboration) {
  const auto lm = load_model_text(R"(
model m {
  parameter A = rotz(pi / 2) * [1, 0, 0];
  parameter n = norm(cross([1, 0, 0], [0, 2, 0]));
  state x = A[2] + n;
}
)", "f.bgm", {});
  EXPECT_EQ(lm.system.parameters[0], "A = [6.123233995736766e-17; 1; 0]");
  EXPECT_EQ(lm.system.parameters[1], "n = 2");
  EXPECT_DOUBLE_EQ(bondsim::testing::var(lm.system, "x").start, 3.0);
}

TEST(Builtins, RegisteredFunctionWithStringAndMatrixArguments) {
  auto& reg = bondsim::graph::builtin_registry();
  reg.add({"test_scaled_part", 2, 2, "test_scaled_part(name, factor)",
           [](const std::vector<bondsim::graph::BuiltinArg>& args, const bondsim::graph::BuiltinContext& ctx) {
             if (!args[0].is_string)
               throw bondsim::SourceError(ctx.where, "found a number, expected a part name");
             if (args[0].text == "bad") throw std::runtime_error("no part named bad");
             const double k = args[1].number.values[0];
             return bondsim::graph::ConstMatrix{3, 1, {k * 1, k * 2, k * static_cast<double>(args[0].text.size())}};
           }});
  const auto lm = load_model_text(R"(
model m {
  parameter c = test_scaled_part("Body0", 2);
  state x[3] = c;
}
)", "b.bgm", {});
  EXPECT_EQ(lm.system.parameters[0], "c = [2; 4; 10]");
  EXPECT_EQ(bondsim::testing::var(lm.system, "x[3]").start, 10);
  auto error_of = [](const std::string& text) {
    try {
      load_model_text(text, "b.bgm", {});
    } catch (const bondsim::SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("model m {\n  parameter c = test_scaled_part(\"bad\", 1);\n}"),
            "b.bgm:2:17: error: found an error in test_scaled_part(): no part named bad, expected "
            "test_scaled_part(name, factor) to succeed");
  EXPECT_EQ(error_of("model m {\n  parameter c = test_scaled_part(3, 1);\n}"),
            "b.bgm:2:17: error: found a number, expected a part name");
  EXPECT_EQ(error_of("model m {\n  parameter c = test_scaled_part(\"x\");\n}"),
            "b.bgm:2:17: error: found 1 argument to test_scaled_part, expected test_scaled_part(name, factor)");
  EXPECT_NE(error_of("model m {\n  variable v;\n  equation v = test_scaled_part(\"x\", t)[1];\n}")
                .find("b.bgm:3:38: error: found the time t in argument 2 of test_scaled_part(), expected a constant"),
            std::string::npos);
}

}  // namespace
