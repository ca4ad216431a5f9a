#include "bondsim/solve/step_polynomial.h"

namespace bondsim::solve {

void StepPolynomial::reset(std::size_t n, int order, double tn) {
  n_ = n;
  order_ = order;
  stride_ = static_cast<std::size_t>(order) + 1;
  tn_ = tn;
  c_.assign(n * stride_, 0.0);
}

double StepPolynomial::value(std::size_t i, double tau) const {
  const double* c = &c_[i * stride_];
  double v = c[order_];
  for (int k = order_ - 1; k >= 0; --k) v = v * tau + c[k];
  return v;
}

double StepPolynomial::slope(std::size_t i, double tau) const {
  const double* c = &c_[i * stride_];
  double v = 0.0;
  for (int k = order_; k >= 1; --k) v = v * tau + static_cast<double>(k) * c[k];
  return v;
}

void StepPolynomial::eval(double t, std::span<const std::uint32_t> ys,
                          std::span<const std::uint32_t> yps, double* y, double* yp) const {
  const double tau = t - tn_;
  for (std::uint32_t i : ys) y[i] = value(i, tau);
  for (std::uint32_t i : yps) yp[i] = slope(i, tau);
}

void StepPolynomial::add_ramp(std::size_t i, double delta, double h) {
  at(i, 0) += delta;
  if (order_ >= 1 && h > 0.0) at(i, 1) += delta / h;
}

void StepPolynomial::eval_all(double t, double* y, double* yp) const {
  const double tau = t - tn_;
  for (std::size_t i = 0; i < n_; ++i) {
    y[i] = value(i, tau);
    yp[i] = slope(i, tau);
  }
}

}  // namespace bondsim::solve
