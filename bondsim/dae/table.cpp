#include "bondsim/dae/table.h"

#include <algorithm>
#include <stdexcept>

namespace bondsim::dae {

InterpolationTable::InterpolationTable(std::vector<double> x, std::vector<double> y, Method method,
                                       std::string name)
    : x_(std::move(x)), y_(std::move(y)), method_(method), name_(std::move(name)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("interpolation table: needs two or more (x, y) pairs");
  for (std::size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("interpolation table: abscissae not increasing");
  if (method_ != Method::Cubic) return;
  // Natural spline: for the inner nodes, h[i-1] m[i-1] + 2 (h[i-1] + h[i]) m[i] + h[i] m[i+1]
  // = 6 (d[i] - d[i-1]) with d the secant slopes, m[0] = m[n-1] = 0.  The system is
  // tridiagonal and diagonally dominant: the Thomas algorithm needs no pivoting.
  m_.assign(n, 0.0);
  if (n < 3) return;
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    d[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  const std::size_t k = n - 2;  // unknowns m[1..n-2]
  std::vector<double> diag(k), upper(k), rhs(k);
  for (std::size_t j = 0; j < k; ++j) {
    diag[j] = 2.0 * (h[j] + h[j + 1]);
    upper[j] = h[j + 1];
    rhs[j] = 6.0 * (d[j + 1] - d[j]);
  }
  for (std::size_t j = 1; j < k; ++j) {  // the sub-diagonal entry of row j is h[j]
    const double w = h[j] / diag[j - 1];
    diag[j] -= w * upper[j - 1];
    rhs[j] -= w * rhs[j - 1];
  }
  m_[k] = rhs[k - 1] / diag[k - 1];
  for (std::size_t j = k - 1; j-- > 0;) m_[j + 1] = (rhs[j] - upper[j] * m_[j + 2]) / diag[j];
}

double InterpolationTable::end_slope(bool last) const {
  const std::size_t i = last ? x_.size() - 2 : 0;
  const double h = x_[i + 1] - x_[i];
  const double secant = (y_[i + 1] - y_[i]) / h;
  if (method_ == Method::Linear) return secant;
  // S'(x) on [x_i, x_i+1] at its left end (A = 1, B = 0) or right end (A = 0, B = 1).
  return last ? secant + h * (m_[i] + 2.0 * m_[i + 1]) / 6.0 : secant - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
}

double InterpolationTable::value(double x, unsigned order) const {
  const std::size_t n = x_.size();
  if (x < x_.front() || x > x_.back()) {
    const bool last = x > x_.back();
    if (order == 0) return (last ? y_.back() : y_.front()) + end_slope(last) * (x - (last ? x_.back() : x_.front()));
    return order == 1 ? end_slope(last) : 0.0;
  }
  // The segment [x_i, x_i+1] holding x; a node belongs to the segment on its right
  // (the last node to the last segment).
  const auto above = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = static_cast<std::size_t>(above - x_.begin());
  i = i == 0 ? 0 : std::min(i - 1, n - 2);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  if (method_ == Method::Linear) {
    if (order == 0) return a * y_[i] + b * y_[i + 1];  // exact at both ends of the segment
    return order == 1 ? (y_[i + 1] - y_[i]) / h : 0.0;
  }
  const double mi = m_[i], mj = m_[i + 1];
  switch (order) {
    case 0: return a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * mi + (b * b * b - b) * mj) * h * h / 6.0;
    case 1: return (y_[i + 1] - y_[i]) / h - (3.0 * a * a - 1.0) * h * mi / 6.0 + (3.0 * b * b - 1.0) * h * mj / 6.0;
    case 2: return a * mi + b * mj;
    case 3: return (mj - mi) / h;
    default: return 0.0;
  }
}

}  // namespace bondsim::dae
