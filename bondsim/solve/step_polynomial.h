#pragma once
// The polynomial IDA integrated over its last step, kept as Taylor coefficients at the
// step's end tn:  y(t) = sum_k c_k (t - tn)^k,  c_k = y^(k)(tn) / k!  (from IDAGetDky,
// which differentiates the same interpolant IDA_NORMAL output uses).  Output rows
// between steps are evaluated from it for just the unknowns the outputs read, instead
// of IDA interpolating every unknown at every output time (with 1 ms outputs and steps
// ten times longer that interpolation was 40% of a multibody run).

#include <cstdint>
#include <span>
#include <vector>

namespace bondsim::solve {

class StepPolynomial {
 public:
  void reset(std::size_t n, int order, double tn);
  // Coefficient k (already divided by k!) of unknown i.
  double& at(std::size_t i, int k) { return c_[i * stride_ + static_cast<std::size_t>(k)]; }

  double tn() const { return tn_; }
  int order() const { return order_; }

  // y and yp at t for the listed unknowns only (the other entries are left alone).
  void eval(double t, std::span<const std::uint32_t> ys, std::span<const std::uint32_t> yps,
            double* y, double* yp) const;
  void eval_all(double t, double* y, double* yp) const;
  // Adds to unknown i the line that is delta at tn and 0 at tn - h: a correction made at
  // the step's end (the projection) reaches the rows inside the step in proportion, so
  // they run from the corrected start of the step to its corrected end.
  void add_ramp(std::size_t i, double delta, double h);

 private:
  double value(std::size_t i, double tau) const;
  double slope(std::size_t i, double tau) const;
  std::vector<double> c_;
  std::size_t n_ = 0, stride_ = 1;
  int order_ = 0;
  double tn_ = 0.0;
};

}  // namespace bondsim::solve
