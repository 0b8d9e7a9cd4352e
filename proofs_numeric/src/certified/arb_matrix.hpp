#pragma once
// Owning handles for Arb's balls and ball matrices (arb_t, arb_mat_t), and the few conversions
// to and from double the certified computations need, each rounding outwards.
#include <arb.h>
#include <arb_mat.h>

#include <Eigen/Dense>

namespace platoon::proofs::arb {

// Frees FLINT's thread-local caches (constants, the mpz pool) when it goes out of scope. On a
// sweep's worker thread they are otherwise lost when the thread ends: LeakSanitizer reported
// them under `certify:`. Declared first in an entry point, it runs after every ball's
// destructor; the caches are rebuilt on the next use.
struct ThreadCacheCleanup {
  ThreadCacheCleanup() = default;
  ThreadCacheCleanup(const ThreadCacheCleanup&) = delete;
  ThreadCacheCleanup& operator=(const ThreadCacheCleanup&) = delete;
  ~ThreadCacheCleanup() { flint_cleanup(); }
};

// 64 bits, one limb (Arb's fast path): 11 bits more than a double, so the radii that
// propagation through thousands of steps accumulates stay below double's resolution in the
// results (on ARCH-COMP PLAD01 the bounds agree with 106 bits' to the 6 digits printed).
inline constexpr slong kPrec = 64;

class Ball {
 public:
  Ball() { arb_init(x_); }
  explicit Ball(double d) : Ball() { arb_set_d(x_, d); }
  Ball(const Ball& o) : Ball() { arb_set(x_, o.x_); }
  Ball& operator=(const Ball& o) {
    arb_set(x_, o.x_);
    return *this;
  }
  ~Ball() { arb_clear(x_); }
  arb_ptr get() noexcept { return x_; }
  arb_srcptr get() const noexcept { return x_; }

 private:
  arb_t x_;
};

class Matrix {
 public:
  Matrix(slong rows, slong cols) { arb_mat_init(m_, rows, cols); }
  Matrix(const Matrix& o) : Matrix(arb_mat_nrows(o.m_), arb_mat_ncols(o.m_)) {
    arb_mat_set(m_, o.m_);
  }
  Matrix& operator=(const Matrix& o) {
    if (this != &o) {
      arb_mat_clear(m_);
      arb_mat_init(m_, arb_mat_nrows(o.m_), arb_mat_ncols(o.m_));
      arb_mat_set(m_, o.m_);
    }
    return *this;
  }
  ~Matrix() { arb_mat_clear(m_); }
  arb_mat_struct* get() noexcept { return m_; }
  const arb_mat_struct* get() const noexcept { return m_; }
  slong rows() const noexcept { return arb_mat_nrows(m_); }
  slong cols() const noexcept { return arb_mat_ncols(m_); }
  arb_ptr at(slong i, slong j) noexcept { return arb_mat_entry(m_, i, j); }
  arb_srcptr at(slong i, slong j) const noexcept { return arb_mat_entry(m_, i, j); }

 private:
  arb_mat_t m_;
};

// The doubles of an Eigen matrix, exactly (a double is a point ball).
Matrix from_eigen(const Eigen::MatrixXd& a);
// The numbers a spec's decimals stand for: each double x read from a decimal is within half an
// ulp of it, |x|·2⁻⁵³, so each entry becomes the ball x ± |x|·2⁻⁵³ — except integers, which a
// double holds exactly.
Matrix from_decimals(const Eigen::MatrixXd& a);
// The radii from_decimals gives a's entries.
Eigen::MatrixXd decimal_radius(const Eigen::MatrixXd& a);
// Each entry the ball mid ± radius (radius of mid's shape, entries ≥ 0); an empty radius:
// from_decimals(mid).
Matrix balls(const Eigen::MatrixXd& mid, const Eigen::MatrixXd& radius);
Matrix product(const Matrix& a, const Matrix& b);
Matrix transpose(const Matrix& a);
// Entrywise |a|: each entry the ball of |x| over x in the entry's ball.
Matrix absolute(const Matrix& a);

// Upper and lower bounds of a ball as doubles, rounded outwards.
double upper(arb_srcptr x);
double lower(arb_srcptr x);
// max |x| and min |x| over the ball (0 when it contains 0), outwards.
double magnitude(arb_srcptr x);
double mignitude(arb_srcptr x);
// A double near the centre and a double bounding the distance from it to every point of the
// ball: x ⊆ [mid − rad, mid + rad].
void mid_rad(arb_srcptr x, double& mid, double& rad);

}  // namespace platoon::proofs::arb
