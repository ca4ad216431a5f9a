#include "bondsim/solve/serial_kernels.h"

#include <cmath>

namespace bondsim::solve {

namespace {

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline double* dat(N_Vector v) { return NV_DATA_S(v); }

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = dat(x), *yd = dat(y);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}
void constant(double c, N_Vector z) {
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = c;
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = dat(x), *yd = dat(y);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = xd[i] * yd[i];
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = dat(x), *yd = dat(y);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = xd[i] / yd[i];
}
void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = c * xd[i];
}
void abs_value(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = std::fabs(xd[i]);
}
void inverse(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}
void add_const(N_Vector x, double b, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = xd[i] + b;
}
double dot(N_Vector x, N_Vector y) {
  const double *xd = dat(x), *yd = dat(y);
  double s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) s += xd[i] * yd[i];
  return s;
}
double max_norm(N_Vector x) {
  const double* xd = dat(x);
  double m = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) m = std::fmax(m, std::fabs(xd[i]));
  return m;
}
double wsqr_sum(N_Vector x, N_Vector w) {
  const double *xd = dat(x), *wd = dat(w);
  double s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}
double wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = dat(x), *wd = dat(w), *idd = dat(id);
  double s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      s += p * p;
    }
  }
  return s;
}
double wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(wsqr_sum(x, w) / static_cast<double>(len(x))); }
double wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(wsqr_sum_mask(x, w, id) / static_cast<double>(len(x)));
}
double minimum(N_Vector x) {
  const double* xd = dat(x);
  double m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i) m = std::fmin(m, xd[i]);
  return m;
}
// z = sum_k c[k] X[k]; z may be X[0].
int linear_combination(int nv, double* c, N_Vector* X, N_Vector z) {
  double* zd = dat(z);
  const sunindextype n = len(z);
  if (nv == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  if (nv == 2) {
    linear_sum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  // Blocked over the vectors so that each element is read and written once per block.
  const double* x0 = dat(X[0]);
  const double* x1 = dat(X[1]);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * x0[i] + c[1] * x1[i];
  int k = 2;
  for (; k + 1 < nv; k += 2) {
    const double *a = dat(X[k]), *b = dat(X[k + 1]);
    const double ca = c[k], cb = c[k + 1];
    for (sunindextype i = 0; i < n; ++i) zd[i] += ca * a[i] + cb * b[i];
  }
  for (; k < nv; ++k) {
    const double* a = dat(X[k]);
    const double ca = c[k];
    for (sunindextype i = 0; i < n; ++i) zd[i] += ca * a[i];
  }
  return 0;
}
// Z[k] = a[k] x + Y[k].
int scale_add_multi(int nv, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = dat(x);
  const sunindextype n = len(x);
  for (int k = 0; k < nv; ++k) {
    const double* yd = dat(Y[k]);
    double* zd = dat(Z[k]);
    const double ak = a[k];
    for (sunindextype i = 0; i < n; ++i) zd[i] = ak * xd[i] + yd[i];
  }
  return 0;
}
int linear_sum_array(int nv, double a, N_Vector* X, double b, N_Vector* Y, N_Vector* Z) {
  for (int k = 0; k < nv; ++k) linear_sum(a, X[k], b, Y[k], Z[k]);
  return 0;
}
int scale_array(int nv, double* c, N_Vector* X, N_Vector* Z) {
  for (int k = 0; k < nv; ++k) scale(c[k], X[k], Z[k]);
  return 0;
}
int const_array(int nv, double c, N_Vector* Z) {
  for (int k = 0; k < nv; ++k) constant(c, Z[k]);
  return 0;
}

}  // namespace

void use_compiled_serial_kernels(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = abs_value;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = minimum;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = minimum;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvwsqrsummasklocal = wsqr_sum_mask;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvlinearsumvectorarray = linear_sum_array;
  o->nvscalevectorarray = scale_array;
  o->nvconstvectorarray = const_array;
}

}  // namespace bondsim::solve
