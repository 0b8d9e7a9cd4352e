#include "arb_matrix.hpp"

#include "step_integral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace platoon::proofs::arb {

Matrix from_eigen(const Eigen::MatrixXd& a) {
  Matrix m(a.rows(), a.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) arb_set_d(m.at(i, j), a(i, j));
  return m;
}

Eigen::MatrixXd decimal_radius(const Eigen::MatrixXd& a) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(a.rows(), a.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      // Integers below 2⁵³ are exact; a subnormal is off by up to 2⁻¹⁰⁷⁵.
      if (a(i, j) != std::round(a(i, j)) || std::fabs(a(i, j)) >= 0x1p53)
        r(i, j) = std::max(std::ldexp(std::fabs(a(i, j)), -53), 0x1p-1074);
  return r;
}

Matrix balls(const Eigen::MatrixXd& mid, const Eigen::MatrixXd& radius) {
  const Eigen::MatrixXd r = radius.size() == 0 ? decimal_radius(mid) : radius;
  Matrix m = from_eigen(mid);
  for (Eigen::Index i = 0; i < mid.rows(); ++i)
    for (Eigen::Index j = 0; j < mid.cols(); ++j)
      if (r(i, j) != 0.0) mag_set_d(arb_radref(m.at(i, j)), r(i, j));  // rounds up
  return m;
}

Matrix from_decimals(const Eigen::MatrixXd& a) {
  return balls(a, Eigen::MatrixXd());
}

Matrix product(const Matrix& a, const Matrix& b) {
  Matrix c(a.rows(), b.cols());
  arb_mat_mul(c.get(), a.get(), b.get(), kPrec);
  return c;
}

Matrix transpose(const Matrix& a) {
  Matrix t(a.cols(), a.rows());
  arb_mat_transpose(t.get(), a.get());
  return t;
}

Matrix absolute(const Matrix& a) {
  Matrix m(a.rows(), a.cols());
  for (slong i = 0; i < a.rows(); ++i)
    for (slong j = 0; j < a.cols(); ++j) arb_abs(m.at(i, j), a.at(i, j));
  return m;
}

namespace {

double to_double(const arf_t x, arf_rnd_t rnd) {
  if (arf_is_nan(x)) return std::numeric_limits<double>::quiet_NaN();
  return arf_get_d(x, rnd);  // ±inf beyond double's range, rounded in the direction asked
}

// One bound of x as a double: `bound` writes an arf bound, rounded outwards by `rnd`.
double bound_of(arb_srcptr x, void (*bound)(arf_t, const arb_t, slong), arf_rnd_t rnd,
                double if_not_finite) {
  if (!arb_is_finite(x)) return if_not_finite;
  arf_t b;
  arf_init(b);
  bound(b, x, kPrec);
  const double d = to_double(b, rnd);
  arf_clear(b);
  return d;
}

}  // namespace

double upper(arb_srcptr x) {
  return bound_of(x, arb_get_ubound_arf, ARF_RND_CEIL, std::numeric_limits<double>::infinity());
}

double lower(arb_srcptr x) {
  return bound_of(x, arb_get_lbound_arf, ARF_RND_FLOOR, -std::numeric_limits<double>::infinity());
}

double magnitude(arb_srcptr x) {
  return bound_of(x, arb_get_abs_ubound_arf, ARF_RND_CEIL, std::numeric_limits<double>::infinity());
}

double mignitude(arb_srcptr x) {
  if (arb_contains_zero(x)) return 0.0;
  return bound_of(x, arb_get_abs_lbound_arf, ARF_RND_FLOOR, 0.0);
}

void mid_rad(arb_srcptr x, double& mid, double& rad) {
  if (!arb_is_finite(x)) {
    mid = 0.0;
    rad = std::numeric_limits<double>::infinity();
    return;
  }
  mid = arf_get_d(arb_midref(x), ARF_RND_NEAR);
  arf_t m;
  arf_init(m);
  arf_set_d(m, mid);
  Ball d;
  arb_sub_arf(d.get(), x, m, kPrec);  // rounding, if any, goes into d's radius
  arf_clear(m);
  rad = magnitude(d.get());
}

}  // namespace platoon::proofs::arb

namespace platoon::proofs::certified {

double abs_integral_upper(arb_srcptr integral, arb_srcptr integrand, arb_srcptr h) {
  if (!arb_contains_zero(integrand)) return arb::magnitude(integral);
  arb::Ball bound;
  arb_mul(bound.get(), integrand, h, arb::kPrec);
  return arb::magnitude(bound.get());
}

}  // namespace platoon::proofs::certified
