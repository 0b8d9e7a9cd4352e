#include "platoon/rt_executor/fast_nvector.hpp"

#include <cmath>

namespace platoon::rt {

namespace {

// Every kernel works on raw arrays of the common length; the vectors of one CVODE instance all
// share it.
struct Arr {
  sunindextype n;
  realtype* d;
};
inline Arr arr(N_Vector v) noexcept {
  return {NV_LENGTH_S(v), NV_DATA_S(v)};
}

// y ← c x + y, with the library's ±1 cases (exactly the same values, one multiply fewer).
void axpy(realtype c, const realtype* x, realtype* y, sunindextype n) {
  if (c == 1.0)
    for (sunindextype i = 0; i < n; ++i) y[i] += x[i];
  else if (c == -1.0)
    for (sunindextype i = 0; i < n; ++i) y[i] -= x[i];
  else
    for (sunindextype i = 0; i < n; ++i) y[i] += c * x[i];
}

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  // The same case analysis as N_VLinearSum_Serial, because the cases round differently
  // (c(x + y) is not c·x + c·y in floating point).
  const sunindextype n = NV_LENGTH_S(x);
  const realtype* xd = NV_DATA_S(x);
  const realtype* yd = NV_DATA_S(y);
  realtype* zd = NV_DATA_S(z);
  if (b == 1.0 && z == y) return axpy(a, xd, NV_DATA_S(y), n);  // y ← a x + y
  if (a == 1.0 && z == x) return axpy(b, yd, NV_DATA_S(x), n);  // x ← b y + x
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
    return;
  }
  if (a == 1.0) {  // z = b y + x
    for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
    return;
  }
  if (b == 1.0) {  // z = a x + y
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
    return;
  }
  if (a == -1.0) {  // z = b y − x
    for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
    return;
  }
  if (b == -1.0) {  // z = a x − y
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void constant(realtype c, N_Vector z) {
  const Arr a = arr(z);
  for (sunindextype i = 0; i < a.n; ++i) a.d[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const Arr a = arr(x);
  const realtype* yd = NV_DATA_S(y);
  realtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < a.n; ++i) zd[i] = a.d[i] * yd[i];
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const Arr a = arr(x);
  const realtype* yd = NV_DATA_S(y);
  realtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < a.n; ++i) zd[i] = a.d[i] / yd[i];
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const Arr a = arr(x);
  realtype* zd = NV_DATA_S(z);
  if (z == x) {
    for (sunindextype i = 0; i < a.n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < a.n; ++i) zd[i] = a.d[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < a.n; ++i) zd[i] = -a.d[i];
  } else {
    for (sunindextype i = 0; i < a.n; ++i) zd[i] = c * a.d[i];
  }
}

void absolute(N_Vector x, N_Vector z) {
  const Arr a = arr(x);
  realtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < a.n; ++i) zd[i] = std::fabs(a.d[i]);
}

void inv(N_Vector x, N_Vector z) {
  const Arr a = arr(x);
  realtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < a.n; ++i) zd[i] = 1.0 / a.d[i];
}

void add_const(N_Vector x, realtype b, N_Vector z) {
  const Arr a = arr(x);
  realtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < a.n; ++i) zd[i] = a.d[i] + b;
}

realtype dot(N_Vector x, N_Vector y) {
  const Arr a = arr(x);
  const realtype* yd = NV_DATA_S(y);
  realtype s = 0.0;
  for (sunindextype i = 0; i < a.n; ++i) s += a.d[i] * yd[i];
  return s;
}

realtype max_norm(N_Vector x) {
  const Arr a = arr(x);
  realtype m = 0.0;
  for (sunindextype i = 0; i < a.n; ++i)
    if (std::fabs(a.d[i]) > m) m = std::fabs(a.d[i]);
  return m;
}

// Σ (x_i w_i)², summed in index order as the serial kernel does.
realtype wsqrsum(N_Vector x, N_Vector w) {
  const Arr a = arr(x);
  const realtype* wd = NV_DATA_S(w);
  realtype s = 0.0;
  for (sunindextype i = 0; i < a.n; ++i) {
    const realtype p = a.d[i] * wd[i];
    s += p * p;
  }
  return s;
}

realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum(x, w) / static_cast<realtype>(NV_LENGTH_S(x)));
}

realtype min_value(N_Vector x) {
  const Arr a = arr(x);
  realtype m = a.d[0];
  for (sunindextype i = 1; i < a.n; ++i)
    if (a.d[i] < m) m = a.d[i];
  return m;
}

void compare(realtype c, N_Vector x, N_Vector z) {
  const Arr a = arr(x);
  realtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < a.n; ++i) zd[i] = std::fabs(a.d[i]) >= c ? 1.0 : 0.0;
}

booleantype inv_test(N_Vector x, N_Vector z) {
  const Arr a = arr(x);
  realtype* zd = NV_DATA_S(z);
  booleantype ok = SUNTRUE;
  for (sunindextype i = 0; i < a.n; ++i) {
    if (a.d[i] == 0.0)
      ok = SUNFALSE;
    else
      zd[i] = 1.0 / a.d[i];
  }
  return ok;
}

}  // namespace

void use_fast_serial_kernels(N_Vector v) noexcept {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inv;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvdotprodlocal = dot;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwsqrsumlocal = wsqrsum;
  o->nvmin = min_value;
  o->nvminlocal = min_value;
  o->nvcompare = compare;
  o->nvinvtest = inv_test;
  o->nvinvtestlocal = inv_test;
}

}  // namespace platoon::rt
