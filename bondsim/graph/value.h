#pragma once
// Values of model expressions during elaboration: a string (for builtins such as
// mesh_volume("PART")) or a rows x cols matrix of scalar expressions in the pool.  A
// scalar is 1x1, a vector is n x 1 (column).  Matrix algebra is expanded into scalar
// expressions here, so the back end only ever sees scalar equations.

#include <string>
#include <vector>

#include "bondsim/dae/expr.h"
#include "bondsim/dae/system.h"

namespace bondsim::graph {

using dae::ExprId;
using dae::ExprPool;

struct Value {
  bool is_string = false;
  std::string str;
  int rows = 1, cols = 1;
  std::vector<ExprId> e;  // row-major, rows * cols entries

  static Value scalar(ExprId id) { return Value{false, {}, 1, 1, {id}}; }
  static Value matrix(int r, int c, std::vector<ExprId> entries) {
    return Value{false, {}, r, c, std::move(entries)};
  }
  static Value text(std::string s) { return Value{true, std::move(s), 0, 0, {}}; }

  bool is_scalar() const { return !is_string && rows == 1 && cols == 1; }
  bool is_vector() const { return !is_string && cols == 1; }  // includes scalars
  ExprId at(int i, int j) const { return e[static_cast<std::size_t>(i * cols + j)]; }
  std::size_t size() const { return e.size(); }
  bool same_shape(const Value& o) const {
    return is_string == o.is_string && rows == o.rows && cols == o.cols;
  }
};

// "a scalar", "a 3-vector", "a 3x3 matrix", "a string": for diagnostics.
std::string shape_text(const Value& v);
std::string shape_text(int rows, int cols);

bool is_constant(const ExprPool& pool, const Value& v);
// Values of a constant numeric Value (row-major); throws std::logic_error if not constant.
std::vector<double> constant_values(const ExprPool& pool, const Value& v);
// A SourceError at `loc` if a constant entry of v is inf or NaN (1/0, log(0), ...): such a
// parameter or start value only fails later, far from where it was written.  `what`
// names the value ("parameter k"); entries that are not constants are left alone.
void require_finite(const ExprPool& pool, const Value& v, const std::string& what, const SourceLoc& loc);

// Algebra on values.  Shape errors throw SourceError at `loc`.
class Algebra {
 public:
  explicit Algebra(ExprPool& pool) : pool_(pool) {}

  Value add(const Value& a, const Value& b, const SourceLoc& loc);
  Value sub(const Value& a, const Value& b, const SourceLoc& loc);
  Value mul(const Value& a, const Value& b, const SourceLoc& loc);  // scalar * M or matrix product
  Value div(const Value& a, const Value& b, const SourceLoc& loc);  // by a scalar
  Value pow(const Value& a, const Value& b, const SourceLoc& loc);  // scalars
  Value neg(const Value& a, const SourceLoc& loc);
  Value scale(ExprId s, const Value& a);
  Value transpose(const Value& a, const SourceLoc& loc);
  // Elementwise unary function (sin of a vector is the vector of sines).
  Value map(dae::Op op, const Value& a, const SourceLoc& loc);
  // Relations and logic on scalars; `==`/`!=` are built from <=, >=.
  Value compare(dae::Op op, const Value& a, const Value& b, const SourceLoc& loc);
  Value equal(const Value& a, const Value& b, bool negate, const SourceLoc& loc);
  Value logic(dae::Op op, const Value& a, const Value& b, const SourceLoc& loc);
  Value logic_not(const Value& a, const SourceLoc& loc);
  // if(c, a, b) with a scalar condition and a, b of one shape.
  Value select(const Value& c, const Value& a, const Value& b, const SourceLoc& loc);

  // Requires a numeric (non-string) value; `what` names it in the error.
  void require_numeric(const Value& v, const std::string& what, const SourceLoc& loc) const;
  void require_scalar(const Value& v, const std::string& what, const SourceLoc& loc) const;

  ExprPool& pool() { return pool_; }

 private:
  Value elementwise(dae::Op op, const Value& a, const Value& b, const char* sym,
                    const SourceLoc& loc);
  ExprPool& pool_;
};

}  // namespace bondsim::graph
