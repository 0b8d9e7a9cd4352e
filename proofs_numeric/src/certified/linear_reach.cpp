// certify_linear_reach (linear_reach.hpp, docs/certification.md). Notation: the grid t_k = k h,
// mode q on step [t_k, t_{k+1}), Φ_q = e^{A_q h}, G_q = ∫_0^h e^{A_q τ} dτ B_q, E_q ⊇ {e^{A_q τ}
// B_q: τ ∈ [0, h]}, F_q ⊇ {e^{A_q τ}: τ ∈ [0, h]}. On a segment of mode q starting at s (step k0),
// the reachable set at s + m h is Φ_q^m R(s) ⊕ Σ_{i<m} Φ_q^i V_q with V_q the set one step of
// input adds; R(s) is kept as Φ(s, 0) X0 ⊕ (the generators of all earlier steps), so its
// support function in any direction is a sum over them (generator_sum.hpp). Balls are never
// propagated through a matrix power step by step (that wraps: |Φ|^m grows where Φ^m decays):
// a direction's enclosure over τ is ℓ_c ± ℓ_r, carried as P_mᵀ ℓ_c ± |P_m|ᵀ ℓ_r with P_m = Φ_q^m.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arb_matrix.hpp"
#include "generator_sum.hpp"
#include "platoon/core/interrupt.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"
#include "step_integral.hpp"

namespace platoon::proofs {

namespace {

using arb::Ball;
using arb::kPrec;
using arb::Matrix;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Φ^m restarts from e^{A m h} every kRestart steps (power() below says why).
constexpr int kRestart = 32;

Matrix identity(slong n) {
  Matrix m(n, n);
  arb_mat_one(m.get());
  return m;
}

// The exact step h = duration / steps as a ball.
Ball step_ball(const LinearReachProblem& p) {
  Ball h(p.duration);
  arb_div_si(h.get(), h.get(), p.steps, kPrec);
  return h;
}

// Σ_{k >= from} M^k X τ^k / k! over τ in [0, h] as a series: the terms M^k X, their factors
// (the ball [0, h^k/k!], 1 for k = 0) and a bound on every entry of the tail beyond them,
// ‖X‖∞ a^{K+1}/(K+1)! / (1 − a/(K+2)) with a = ‖M‖∞ h (infinite if a >= K + 2). Keeping τ a
// scalar keeps the terms' correlation, where the exponential of the ball matrix M·[0, h] would
// take every entry's interval as independent (on a stiff loop, tenfold wider); applying a
// direction to the terms before their factors keeps the cancellations of cᵀ M^k X.
struct Series {
  std::vector<Matrix> terms;
  std::vector<Ball> factors;
  Ball tail;  // as a magnitude: every entry within ± tail
};

Series series_over_step(const Matrix& M, const Matrix& X, const Ball& h, int from) {
  Series out;
  Matrix term = X;
  Ball coef(1.0);  // h^k / k!
  mag_t mnorm, xnorm;
  mag_init(mnorm), mag_init(xnorm);
  arb_mat_bound_inf_norm(mnorm, M.get());
  arb_mat_bound_inf_norm(xnorm, X.get());
  Ball a, xn;
  arf_set_mag(arb_midref(a.get()), mnorm);
  arf_set_mag(arb_midref(xn.get()), xnorm);
  mag_clear(mnorm), mag_clear(xnorm);
  arb_mul(a.get(), a.get(), h.get(), kPrec);
  const double a_up = arb::upper(a.get());
  int k = 0;
  for (;; ++k) {
    if (k >= from) {
      Ball z;
      if (k == 0) {
        arb_one(z.get());  // τ⁰ = 1 throughout
      } else {
        arb_mul_2exp_si(z.get(), coef.get(), -1);  // [0, coef] = coef/2 ± coef/2
        Ball half = z;
        arb_add_error(z.get(), half.get());
      }
      out.terms.push_back(term);
      out.factors.push_back(z);
    }
    term = arb::product(M, term);
    arb_mul(coef.get(), coef.get(), h.get(), kPrec);
    arb_div_si(coef.get(), coef.get(), k + 1, kPrec);
    // Stop once the next term's bound is below 2⁻⁶⁴ of the first's (the tail, bounded and added
    // as a radius, is then below the results' resolution), or give up (the tail is infinite).
    Ball next, fact;
    arb_pow_ui(next.get(), a.get(), static_cast<ulong>(k + 1), kPrec);
    arb_fac_ui(fact.get(), static_cast<ulong>(k + 1), kPrec);
    arb_div(next.get(), next.get(), fact.get(), kPrec);
    if ((k + 1 >= from && k + 1 >= 2 && arb::upper(next.get()) < 0x1p-64 && a_up < k + 2) ||
        k > 200)
      break;
  }
  Ball fact, ratio;
  arb_pow_ui(out.tail.get(), a.get(), static_cast<ulong>(k + 1), kPrec);
  arb_fac_ui(fact.get(), static_cast<ulong>(k + 1), kPrec);
  arb_div(out.tail.get(), out.tail.get(), fact.get(), kPrec);
  arb_div_si(ratio.get(), a.get(), k + 2, kPrec);
  arb_sub_si(ratio.get(), ratio.get(), 1, kPrec);
  arb_neg(ratio.get(), ratio.get());
  arb_div(out.tail.get(), out.tail.get(), ratio.get(), kPrec);
  arb_mul(out.tail.get(), out.tail.get(), xn.get(), kPrec);
  if (!(a_up < k + 2)) arb_indeterminate(out.tail.get());
  return out;
}

// The series summed entrywise: a ball matrix holding M^{from}… X for every τ in [0, h].
Matrix taylor_over_step(const Matrix& M, const Matrix& X, const Ball& h, int from) {
  const Series ser = series_over_step(M, X, h, from);
  Matrix sum(X.rows(), X.cols());
  Ball t;
  for (std::size_t k = 0; k < ser.terms.size(); ++k)
    for (slong i = 0; i < X.rows(); ++i)
      for (slong j = 0; j < X.cols(); ++j) {
        arb_mul(t.get(), ser.terms[k].at(i, j), ser.factors[k].get(), kPrec);
        arb_add(sum.at(i, j), sum.at(i, j), t.get(), kPrec);
      }
  for (slong i = 0; i < X.rows(); ++i)
    for (slong j = 0; j < X.cols(); ++j) arb_add_error(sum.at(i, j), ser.tail.get());
  return sum;
}

struct ModeData {
  Matrix Phi, G, E;
  // e^{Aτ}B = G/h + (τ − h/2) AB + ρ(τ) on the step, |ρ| <= stray entrywise (second order).
  Matrix AB, stray;
  Matrix A;  // A_q as balls (its decimals)
  // What each step needs of Φ^r, r < kRestart (power() says why): (Φ^r)ᵀ, |Φ^r|ᵀ, Φ^r [G AB],
  // |Φ^r| stray.
  std::vector<Matrix> pows_t, abs_pows_t, pows_gw, abs_pows_stray;
  Series integrand;  // e^{Aτ} B over the step, for directions applied term by term
  ModeData(slong n, slong p) : Phi(n, n), G(n, p), E(n, p), AB(n, p), stray(n, p), A(n, n) {}
};

ModeData mode_data(const LinearMode& mode, const Ball& h) {
  const slong n = mode.A.rows(), p = mode.B.cols();
  ModeData d(n, p);
  // Φ and G from one exponential: e^{[[A, B], [0, 0]] h} = [[Φ, G], [0, I]] (Van Loan 1978).
  Matrix M(n + p, n + p);
  const Matrix A = arb::balls(mode.A, mode.A_radius), B = arb::balls(mode.B, mode.B_radius);
  for (slong i = 0; i < n; ++i) {
    for (slong j = 0; j < n; ++j) arb_mul(M.at(i, j), A.at(i, j), h.get(), kPrec);
    for (slong j = 0; j < p; ++j) arb_mul(M.at(i, n + j), B.at(i, j), h.get(), kPrec);
  }
  Matrix X(n + p, n + p);
  arb_mat_exp(X.get(), M.get(), kPrec);
  for (slong i = 0; i < n; ++i) {
    for (slong j = 0; j < n; ++j) arb_set(d.Phi.at(i, j), X.at(i, j));
    for (slong j = 0; j < p; ++j) arb_set(d.G.at(i, j), X.at(i, n + j));
  }
  // E ⊇ {e^{Aτ} B: τ ∈ [0, h]} from the series in the scalar τ (taylor_over_step).
  d.E = taylor_over_step(A, B, h, 0);
  d.integrand = series_over_step(A, B, h, 0);
  d.A = A;
  // ρ(τ) = Σ_{k>=2} A^k B (τ^k/k! − h^k/(k+1)!): each coefficient within h^k/k! of 0, the
  // series' tail (beyond its last term, for both parts) within twice its bound.
  d.AB = arb::product(A, B);
  for (slong i = 0; i < n; ++i)
    for (slong j = 0; j < p; ++j) {
      Ball sum, t;
      for (std::size_t k = 2; k < d.integrand.terms.size(); ++k) {
        arb_mul(t.get(), d.integrand.terms[k].at(i, j), d.integrand.factors[k].get(), kPrec);
        Ball m(arb::magnitude(t.get()));
        arb_add(sum.get(), sum.get(), m.get(), kPrec);
      }
      Ball tail2;
      arb_mul_2exp_si(tail2.get(), d.integrand.tail.get(), 1);
      arb_add(sum.get(), sum.get(), tail2.get(), kPrec);
      arb_set_d(d.stray.at(i, j), arb::upper(sum.get()));
    }
  Matrix GW(n, 2 * p);
  for (slong i = 0; i < n; ++i)
    for (slong j = 0; j < p; ++j) {
      arb_set(GW.at(i, j), d.G.at(i, j));
      arb_set(GW.at(i, p + j), d.AB.at(i, j));
    }
  std::vector<Matrix> pows{identity(n)};  // only to derive the four below
  for (int r = 1; r < kRestart; ++r) pows.push_back(arb::product(pows.back(), d.Phi));
  for (const Matrix& P : pows) {
    const Matrix absP = arb::absolute(P);
    d.pows_t.push_back(arb::transpose(P));
    d.abs_pows_t.push_back(arb::transpose(absP));
    d.pows_gw.push_back(arb::product(P, GW));
    d.abs_pows_stray.push_back(arb::product(absP, d.stray));
  }
  return d;
}

// Φ_q^m as e^{A_q m h} from Arb's own exponential. Multiplying ball matrices step by step would
// grow the radii like |Φ|^m (entrywise absolute values: the wrapping effect), which for a stiff
// loop (a CACC chain's 1/τ = 10 s⁻¹ entries over 10,000 steps) is e^{1000} where Φ^m decays;
// the exponential's scaling and squaring takes a few dozen products at most.
Matrix power(const ModeData& d, int m, const Ball& h) {
  Ball t;
  arb_mul_si(t.get(), h.get(), m, kPrec);
  Matrix At(d.A.rows(), d.A.cols()), out(d.A.rows(), d.A.cols());
  arb_mat_scalar_mul_arb(At.get(), d.A.get(), t.get(), kPrec);
  arb_mat_exp(out.get(), At.get(), kPrec);
  return out;
}

// The mode of each step, and the runs of one mode.
struct Segment {
  int first = 0, steps = 0, mode = 0;
};
std::vector<Segment> segments(const LinearReachProblem& p) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i < p.schedule.size(); ++i) {
    const int first = static_cast<int>(std::lround(p.schedule[i].start / p.duration * p.steps));
    const int last =
        i + 1 < p.schedule.size()
            ? static_cast<int>(std::lround(p.schedule[i + 1].start / p.duration * p.steps))
            : p.steps;
    if (last <= first) continue;
    if (!out.empty() && out.back().mode == p.schedule[i].mode)
      out.back().steps += last - first;
    else
      out.push_back({first, last - first, p.schedule[i].mode});
  }
  return out;
}

// x ⊆ mid ± rad in doubles, entrywise.
void to_doubles(const Matrix& v, slong col, std::vector<double>& mid, std::vector<double>& rad) {
  for (slong i = 0; i < v.rows(); ++i) arb::mid_rad(v.at(i, col), mid[i], rad[i]);
}

// Upper bound of σ·(aᵀ v[:, col]) for a ball vector v and a point-ball vector a.
void dot_column(Ball& out, const Matrix& a, slong a_col, const Matrix& v, slong v_col) {
  arb_zero(out.get());
  Ball t;
  for (slong i = 0; i < v.rows(); ++i) {
    arb_mul(t.get(), a.at(i, a_col), v.at(i, v_col), kPrec);
    arb_add(out.get(), out.get(), t.get(), kPrec);
  }
}

// {dᵀ e^{Aτ} B_j: τ ∈ [0, h]} for every d in column col of the ball matrix D: Σ_k (dᵀ A^k B_j)
// [0, h^k/k!] plus ‖d‖₁ times the tail.
void integrand_along(Ball& out, const Series& ser, slong j, const Matrix& D, slong col) {
  arb_zero(out.get());
  Ball c;
  for (std::size_t k = 0; k < ser.terms.size(); ++k) {
    dot_column(c, ser.terms[k], j, D, col);
    arb_mul(c.get(), c.get(), ser.factors[k].get(), kPrec);
    arb_add(out.get(), out.get(), c.get(), kPrec);
  }
  Ball norm1;
  for (slong i = 0; i < D.rows(); ++i) {
    Ball m(arb::magnitude(D.at(i, col)));
    arb_add(norm1.get(), norm1.get(), m.get(), kPrec);
  }
  arb_mul(norm1.get(), norm1.get(), ser.tail.get(), kPrec);
  arb_add_error(out.get(), norm1.get());
}

// What one step of mode q adds in direction d (column col of D), for sign σ: an upper bound of
// ρ(σ d, V_q) over every d in the ball, and (for point directions) a value bang-bang inputs
// constant over the step reach.
struct StepSupport {
  std::array<Ball, 2> upper, lower;  // per sign σ = +1, −1; sums of bounds in Arb (either sign)
};
// `coarse`: the integrand's enclosure from E entrywise (one dot product, no cancellation kept),
// enough for the second-order direction.
StepSupport step_support(const ModeData& m, const Matrix& D, slong col,
                         const std::vector<Ball>& w_mid, const std::vector<Ball>& w_rad,
                         const Ball& h, bool coarse = false) {
  StepSupport s;
  Ball yG, yE, t;
  for (slong j = 0; j < m.G.cols(); ++j) {
    dot_column(yG, m.G, j, D, col);
    if (coarse)
      dot_column(yE, m.E, j, D, col);
    else
      integrand_along(yE, m.integrand, j, D, col);
    const Ball &mid = w_mid[static_cast<std::size_t>(j)], &rad = w_rad[static_cast<std::size_t>(j)];
    Ball up(certified::abs_integral_upper(yG.get(), yE.get(), h.get())),
        lo(arb::mignitude(yG.get()));
    arb_mul(up.get(), up.get(), rad.get(), kPrec);
    arb_mul(lo.get(), lo.get(), rad.get(), kPrec);
    for (int sg = 0; sg < 2; ++sg) {
      arb_mul(t.get(), mid.get(), yG.get(), kPrec);
      if (sg == 1) arb_neg(t.get(), t.get());
      Ball u, l;
      arb_add(u.get(), up.get(), t.get(), kPrec);
      arb_add(l.get(), lo.get(), t.get(), kPrec);
      Ball ub(arb::upper(u.get())), lb(arb::lower(l.get()));
      arb_add(s.upper[sg].get(), s.upper[sg].get(), ub.get(), kPrec);
      arb_add(s.lower[sg].get(), s.lower[sg].get(), lb.get(), kPrec);
    }
  }
  return s;
}

// Per output and sign, per step: the certified bound over the step, the value reached at its
// start.
struct Track {
  std::vector<double> certified, attained;
};

}  // namespace

const char* verdict_name(CertifiedVerdict v) noexcept {
  switch (v) {
    case CertifiedVerdict::certified:
      return "certified";
    case CertifiedVerdict::falsified:
      return "falsified";
    case CertifiedVerdict::inconclusive:
      return "inconclusive";
    case CertifiedVerdict::not_certifiable:
      return "not certifiable";
  }
  return "?";
}

LinearReachResult certify_linear_reach(const LinearReachProblem& problem) {
  const arb::ThreadCacheCleanup cleanup;
  validate(problem);
  const slong n = problem.modes[0].A.rows(), p = problem.modes[0].B.cols();
  // Bounds on the same output share its directions: `dir_of[b]` is bound b's column of L.
  std::vector<const OutputBound*> unique;
  std::vector<std::size_t> dir_of;
  for (const OutputBound& b : problem.outputs) {
    std::size_t u = 0;
    while (u < unique.size() &&
           !(unique[u]->c == b.c && unique[u]->c_radius.size() == b.c_radius.size() &&
             unique[u]->c_radius == b.c_radius))
      ++u;
    if (u == unique.size()) unique.push_back(&b);
    dir_of.push_back(u);
  }
  const slong outs = static_cast<slong>(unique.size());
  const Ball h = step_ball(problem);
  const double h_up = arb::upper(h.get());
  // The boxes as centre and radius balls around the exact (lo + hi)/2 and (hi − lo)/2 of the
  // doubles read: a bang-bang input mid ± rad is then exactly lo or hi, so the attained values
  // use admissible inputs only, and the certified ones cover the whole box.
  const auto centre_radius = [](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                std::vector<Ball>& mid, std::vector<Ball>& rad) {
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      Ball l(lo[i]), u(hi[i]), m, r;
      arb_add(m.get(), u.get(), l.get(), kPrec);
      arb_mul_2exp_si(m.get(), m.get(), -1);
      arb_sub(r.get(), u.get(), l.get(), kPrec);
      arb_mul_2exp_si(r.get(), r.get(), -1);
      mid.push_back(m);
      rad.push_back(r);
    }
  };
  std::vector<Ball> w_mid, w_rad, x_mid, x_rad;
  centre_radius(problem.w_lo, problem.w_hi, w_mid, w_rad);
  centre_radius(problem.x0_lo, problem.x0_hi, x_mid, x_rad);

  // x(0) = 0, the usual case, needs no initial-set term.
  const bool x0_box = !(problem.x0_lo.isZero(0) && problem.x0_hi.isZero(0));
  std::vector<ModeData> modes;
  for (const LinearMode& m : problem.modes) modes.push_back(mode_data(m, h));

  Eigen::MatrixXd L(n, outs), L_radius(n, outs);
  bool radii = false;
  for (slong o = 0; o < outs; ++o) {
    const OutputBound& b = *unique[static_cast<std::size_t>(o)];
    L.col(o) = b.c.transpose();
    radii = radii || b.c_radius.size() > 0;
  }
  if (radii)  // every column as balls: a decimal's as from_decimals makes it
    for (slong o = 0; o < outs; ++o) {
      const OutputBound& b = *unique[static_cast<std::size_t>(o)];
      if (b.c_radius.size() > 0)
        L_radius.col(o) = b.c_radius.transpose();
      else
        L_radius.col(o) = arb::decimal_radius(b.c.transpose());
    }
  const Matrix Lb = arb::balls(L, radii ? L_radius : Eigen::MatrixXd());

  // The reachable set at the current segment's start: Φ(s, 0) X0 ⊕ Σ mid_w-part ⊕ generators.
  Matrix Phi0 = identity(n);
  Matrix S(n, 1);  // Σ of every earlier step's G-part times the input's centre
  certified::GeneratorSet gens;
  gens.n = static_cast<int>(n);
  gens.h = h_up;
  Matrix V(n, 0), Stray(n, 0), W(n, 0);  // the generators, their first-order and second-order
                                         // straying, as balls

  const int N = problem.steps;
  std::vector<std::array<Track, 2>> track(outs);
  for (auto& t : track)
    for (auto& s : t) s.certified.assign(N, kInf), s.attained.assign(N, -kInf);

  std::vector<double> dm(n), dr(n);
  for (const Segment& seg : segments(problem)) {
    const ModeData& md = modes[seg.mode];
    // Between t_k and t_k + h the output is bounded through the direction e^{Aᵀτ}ℓ = ℓ + τAᵀℓ +
    // r(τ): ρ is sublinear and convex along ℓ + τAᵀℓ, so over the step it is at most
    //   max(ρ(ℓ), ρ(ℓ + hAᵀℓ)) + sup ρ(r(τ)),   r(τ) ∈ Σ_{k>=2} (Aᵀ)^k ℓ [0, h^k/k!],
    // second order in h (the first-order term's extremes are taken, not enclosed).
    const Matrix At = arb::transpose(md.A);
    Matrix L1 = arb::product(At, Lb);
    for (slong i = 0; i < n; ++i)
      for (slong o = 0; o < outs; ++o) {
        arb_mul(L1.at(i, o), L1.at(i, o), h.get(), kPrec);
        arb_add(L1.at(i, o), L1.at(i, o), Lb.at(i, o), kPrec);
      }
    const Matrix R2 = taylor_over_step(At, Lb, h, 2);
    Matrix Lc(n, outs), Lr(n, outs);
    for (slong i = 0; i < n; ++i)
      for (slong o = 0; o < outs; ++o) {
        arb_get_mid_arb(Lc.at(i, o), R2.at(i, o));
        arb_get_rad_arb(Lr.at(i, o), R2.at(i, o));
      }
    // The last partial step's input: at most h·max(0, sup of the integrand).
    const Matrix EtL = arb::product(arb::transpose(md.E), Lb);
    std::vector<std::array<double, 2>> partial(outs);
    for (slong o = 0; o < outs; ++o)
      for (int s = 0; s < 2; ++s) {
        Ball sum, t;
        for (slong j = 0; j < p; ++j) {
          Ball mid = w_mid[static_cast<std::size_t>(j)], mag(arb::magnitude(EtL.at(j, o)));
          const Ball& rad = w_rad[static_cast<std::size_t>(j)];
          if (s == 1) arb_neg(mid.get(), mid.get());
          arb_mul(t.get(), mid.get(), EtL.at(j, o), kPrec);
          arb_add(sum.get(), sum.get(), t.get(), kPrec);
          arb_mul(t.get(), rad.get(), mag.get(), kPrec);
          arb_add(sum.get(), sum.get(), t.get(), kPrec);
        }
        arb_mul(sum.get(), sum.get(), h.get(), kPrec);
        partial[o][s] = std::max(0.0, arb::upper(sum.get()));
      }

    // Per kind of direction (0: ℓ, 1: ℓ + hAᵀℓ, 2: r's ball), output and sign: the segment's own
    // steps so far; for kind 0 also what bang-bang inputs reach.
    std::vector<std::array<std::array<Ball, 2>, 3>> acc_up(outs);
    std::vector<std::array<Ball, 2>> acc_lo(outs);
    // P_m = Φ^m = base · Φ^r with base = e^{A (m − r) h} fresh every kRestart steps; what a step
    // needs of P comes from base's products, made once per block, and Φ^r's, made once per mode
    // (|P| is bounded by |base| |Φ^r|).
    Matrix base = identity(n), abs_base = identity(n), base_t_l(n, 3 * outs),
           abs_base_t_lr(n, outs);
    Matrix L3(n, 3 * outs);
    for (slong i = 0; i < n; ++i)
      for (slong o = 0; o < outs; ++o) {
        arb_set(L3.at(i, o), Lb.at(i, o));
        arb_set(L3.at(i, outs + o), L1.at(i, o));
        arb_set(L3.at(i, 2 * outs + o), Lc.at(i, o));
      }
    const bool last_segment = seg.first + seg.steps == problem.steps;
    Matrix newV(n, static_cast<slong>(seg.steps) * p),
        newStray(n, static_cast<slong>(seg.steps) * p), newW(n, static_cast<slong>(seg.steps) * p);
    Matrix Snew(n, 1);
    std::array<Matrix, 3> dirs{Matrix(n, outs), Matrix(n, outs), Matrix(n, outs)};
    Matrix x0dir(n, outs);
    const Matrix Phi0t = arb::transpose(Phi0);
    Ball t, yS;
    std::vector<std::array<std::array<double, 2>, 3>> up(outs);
    for (int m = 0; m < seg.steps; ++m) {
      const int k = seg.first + m;
      const int r = m % kRestart;
      if (r == 0) core::throw_if_interrupted();  // every 32 steps: under 0.1 s on the CACC chain
      if (r == 0) {
        if (m > 0) base = power(md, m, h);
        abs_base = arb::absolute(base);
        base_t_l = arb::product(arb::transpose(base), L3);
        abs_base_t_lr = arb::product(arb::transpose(abs_base), Lr);
      }
      const Matrix all = arb::product(md.pows_t[static_cast<std::size_t>(r)], base_t_l);
      for (int kind = 0; kind < 3; ++kind)
        for (slong i = 0; i < n; ++i)
          for (slong o = 0; o < outs; ++o)
            arb_set(dirs[static_cast<std::size_t>(kind)].at(i, o), all.at(i, kind * outs + o));
      const Matrix spread = arb::product(md.abs_pows_t[static_cast<std::size_t>(r)], abs_base_t_lr);
      for (slong i = 0; i < n; ++i)
        for (slong o = 0; o < outs; ++o) {
          Ball r(arb::upper(spread.at(i, o)));
          arb_add_error(dirs[2].at(i, o), r.get());
        }
      for (int kind = 0; kind < 3; ++kind) {
        const Matrix& D = dirs[static_cast<std::size_t>(kind)];
        if (x0_box) x0dir = arb::product(Phi0t, D);
        for (slong o = 0; o < outs; ++o) {
          to_doubles(D, o, dm, dr);
          const certified::AbsSum a = gens.size() > 0
                                          ? certified::abs_sum(gens, dm.data(), dr.data())
                                          : certified::AbsSum{};
          dot_column(yS, S, 0, D, o);
          for (int s = 0; s < 2; ++s) {
            const int sigma = s == 0 ? 1 : -1;
            Ball mid_part, x_up, x_lo;
            arb_mul_si(mid_part.get(), yS.get(), sigma, kPrec);
            for (slong i = 0; x0_box && i < n; ++i) {
              const Ball &cm = x_mid[static_cast<std::size_t>(i)],
                         &cr = x_rad[static_cast<std::size_t>(i)];
              Ball c, mag(arb::magnitude(x0dir.at(i, o))), mig(arb::mignitude(x0dir.at(i, o)));
              arb_mul_si(c.get(), x0dir.at(i, o), sigma, kPrec);
              arb_mul(c.get(), c.get(), cm.get(), kPrec);
              arb_add(x_up.get(), x_up.get(), c.get(), kPrec);
              arb_add(x_lo.get(), x_lo.get(), c.get(), kPrec);
              arb_mul(mag.get(), mag.get(), cr.get(), kPrec);
              arb_mul(mig.get(), mig.get(), cr.get(), kPrec);
              arb_add(x_up.get(), x_up.get(), mag.get(), kPrec);
              arb_add(x_lo.get(), x_lo.get(), mig.get(), kPrec);
            }
            Ball u(a.upper);
            arb_add(u.get(), u.get(), mid_part.get(), kPrec);
            arb_add(u.get(), u.get(), x_up.get(), kPrec);
            arb_add(u.get(), u.get(), acc_up[o][kind][s].get(), kPrec);
            up[o][kind][s] = arb::upper(u.get());
            if (kind == 0) {
              // What a bang-bang input, constant on each step, reaches at t_k.
              Ball lo(a.lower);
              arb_add(lo.get(), lo.get(), mid_part.get(), kPrec);
              arb_add(lo.get(), lo.get(), x_lo.get(), kPrec);
              arb_add(lo.get(), lo.get(), acc_lo[o][s].get(), kPrec);
              track[o][s].attained[k] = arb::lower(lo.get());
            }
          }
        }
      }
      for (slong o = 0; o < outs; ++o)
        for (int s = 0; s < 2; ++s) {
          Ball c(std::max(up[o][0][s], up[o][1][s])), r2(up[o][2][s]), part(partial[o][s]);
          arb_add(c.get(), c.get(), r2.get(), kPrec);
          arb_add(c.get(), c.get(), part.get(), kPrec);
          track[o][s].certified[k] = arb::upper(c.get());
        }
      // This step's contribution to the later instants of the segment, in the directions of P.
      for (slong o = 0; o < outs; ++o)
        for (int kind = 0; kind < 3; ++kind) {
          const StepSupport st =
              step_support(md, dirs[static_cast<std::size_t>(kind)], o, w_mid, w_rad, h, kind == 2);
          for (int s = 0; s < 2; ++s) {
            arb_add(acc_up[o][kind][s].get(), acc_up[o][kind][s].get(), st.upper[s].get(), kPrec);
            if (kind == 0)
              arb_add(acc_lo[o][s].get(), acc_lo[o][s].get(), st.lower[s].get(), kPrec);
          }
        }
      // The generator this step leaves at the segment's end: step seg.steps − 1 − m.
      if (last_segment) continue;  // its generators would be read by no later segment
      const Matrix PGW = arb::product(base, md.pows_gw[static_cast<std::size_t>(r)]);
      const Matrix PS = arb::product(abs_base, md.abs_pows_stray[static_cast<std::size_t>(r)]);
      for (slong j = 0; j < p; ++j) {
        const slong col = static_cast<slong>(m) * p + j;
        const Ball &rad = w_rad[static_cast<std::size_t>(j)],
                   &mid = w_mid[static_cast<std::size_t>(j)];
        for (slong i = 0; i < n; ++i) {
          arb_mul(newV.at(i, col), PGW.at(i, j), rad.get(), kPrec);
          arb_mul(newStray.at(i, col), PS.at(i, j), rad.get(), kPrec);
          arb_mul(newW.at(i, col), PGW.at(i, p + j), rad.get(), kPrec);
          arb_mul(t.get(), PGW.at(i, j), mid.get(), kPrec);
          arb_add(Snew.at(i, 0), Snew.at(i, 0), t.get(), kPrec);
        }
      }
    }
    if (last_segment) break;
    // Move the set to the segment's end: R(s') = Q R(s) ⊕ the segment's own steps, Q = Φ_q^M.
    const Matrix Q = power(md, seg.steps, h);
    Phi0 = arb::product(Q, Phi0);
    Matrix S2 = arb::product(Q, S);
    arb_mat_add(S.get(), S2.get(), Snew.get(), kPrec);
    Matrix V2 = arb::product(Q, V);
    Matrix Stray2 = arb::product(arb::absolute(Q), Stray);
    Matrix W2 = arb::product(Q, W);
    const slong all = V2.cols() + newV.cols();
    Matrix allV(n, all), allS(n, all), allW(n, all);
    for (slong i = 0; i < n; ++i) {
      for (slong g = 0; g < V2.cols(); ++g) {
        arb_set(allV.at(i, g), V2.at(i, g));
        arb_set(allS.at(i, g), Stray2.at(i, g));
        arb_set(allW.at(i, g), W2.at(i, g));
      }
      for (slong g = 0; g < newV.cols(); ++g) {
        arb_set(allV.at(i, V2.cols() + g), newV.at(i, g));
        arb_set(allS.at(i, V2.cols() + g), newStray.at(i, g));
        arb_set(allW.at(i, V2.cols() + g), newW.at(i, g));
      }
    }
    V = allV;
    Stray = allS;
    W = allW;
    gens = certified::GeneratorSet{};
    gens.n = static_cast<int>(n);
    gens.h = h_up;
    std::vector<double> mid(n), rad(n), wmid(n), wrad(n);
    for (slong g = 0; g < V.cols(); ++g) {
      to_doubles(V, g, mid, rad);
      to_doubles(W, g, wmid, wrad);
      double r = 0.0, wr = 0.0, st = 0.0;
      for (slong i = 0; i < n; ++i) {
        r = std::max(r, rad[i]);
        wr = std::max(wr, wrad[i]);
        st = std::max(st, arb::upper(Stray.at(i, g)));
      }
      gens.add(mid.data(), r, wmid.data(), wr, st);
    }
  }

  LinearReachResult result;
  result.step = problem.duration / problem.steps;
  for (std::size_t i = 0; i < problem.outputs.size(); ++i) {
    const OutputBound& b = problem.outputs[i];
    const std::size_t o = dir_of[i];
    OutputReach r;
    r.name = b.name;
    r.certified_lo = kInf, r.certified_hi = -kInf;
    r.attained_lo = kInf, r.attained_hi = -kInf;
    bool finite = true;
    for (int k = 0; k < N; ++k) {
      const double t0 = problem.duration * k / N, t1 = problem.duration * (k + 1) / N;
      // The steps whose closed interval meets the window; a step only touching it at an end is
      // left to its neighbour inside (a window of one instant keeps the steps touching it).
      const bool meets =
          b.start < b.end ? t1 > b.start && t0 < b.end : t0 <= b.start && b.start <= t1;
      if (!meets) continue;
      const double hi = track[o][0].certified[k], lo = -track[o][1].certified[k];
      finite = finite && std::isfinite(hi) && std::isfinite(lo);
      if (hi > r.certified_hi) r.certified_hi = hi, r.certified_hi_time = t0;
      if (lo < r.certified_lo) r.certified_lo = lo, r.certified_lo_time = t0;
      if (t0 < b.start) continue;  // the attained values are at t0, which must be in the window
      const double ahi = track[o][0].attained[k], alo = -track[o][1].attained[k];
      if (ahi > r.attained_hi) r.attained_hi = ahi, r.attained_hi_time = t0;
      if (alo < r.attained_lo) r.attained_lo = alo, r.attained_lo_time = t0;
    }
    r.margin = std::min(r.certified_lo - b.lo, b.hi - r.certified_hi);
    r.attained_margin = std::min(r.attained_lo - b.lo, b.hi - r.attained_hi);
    if (!finite)
      r.verdict = CertifiedVerdict::not_certifiable;
    else if (r.margin >= 0)
      r.verdict = CertifiedVerdict::certified;
    else if (r.attained_margin < 0)
      r.verdict = CertifiedVerdict::falsified;
    else
      r.verdict = CertifiedVerdict::inconclusive;
    result.outputs.push_back(r);
  }
  return result;
}

}  // namespace platoon::proofs
