#pragma once
// An interpolation table y(x) over strictly increasing abscissae: piecewise linear, or a
// natural cubic spline (second derivative zero at both ends).  Outside [x_first, x_last]
// both continue along the tangent at the nearer end (the value and, for the spline, the
// first and second derivatives stay continuous there).
//
// The expression pool holds tables and refers to them from Op::Table nodes, which carry
// a derivative order: value(x, k) is the k-th derivative of the interpolant, so der()
// of a table, the analytic Jacobian and index reduction differentiate the interpolant
// itself (a spline's derivative is the spline's derivative, not a finite difference).
// The highest order that is not identically zero is piecewise constant: 1 for linear
// (the segment's slope), 3 for cubic; beyond it the pool builds the constant 0.

#include <string>
#include <vector>

namespace bondsim::dae {

class InterpolationTable {
 public:
  enum class Method { Linear, Cubic };

  // x strictly increasing, x.size() == y.size() >= 2 (the caller checks and reports
  // bad data where it came from; this throws std::invalid_argument).  `name` is how the
  // table is printed (`bondsim check`).
  InterpolationTable(std::vector<double> x, std::vector<double> y, Method method, std::string name);

  // The order-th derivative of the interpolant at x (order 0: the value).  At a node the
  // value is the tabulated one exactly; a piecewise-constant derivative takes the
  // segment to the right of the node.
  double value(double x, unsigned order) const;

  unsigned max_order() const { return method_ == Method::Linear ? 1 : 3; }
  Method method() const { return method_; }
  const std::string& name() const { return name_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  double end_slope(bool last) const;

  std::vector<double> x_, y_;
  std::vector<double> m_;  // Cubic: the second derivative at each node
  Method method_;
  std::string name_;
};

}  // namespace bondsim::dae
