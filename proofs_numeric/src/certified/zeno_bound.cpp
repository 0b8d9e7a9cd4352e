// The registry of certified inter-event bounds (certified_zeno.hpp), and `tabuada`'s (`event`'s:
// event_zeno.cpp).
#include <arb.h>
#include <arb_mat.h>

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "arb_matrix.hpp"
#include "event_zeno.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/tabuada_loop.hpp"
#include "platoon/proofs_numeric/certified_zeno.hpp"

namespace platoon::proofs {

namespace {

using arb::Ball;
using arb::kPrec;

std::optional<CertifiedZenoBound> tabuada_provider(const core::Scenario& s, double);

// The built-ins, then a plug-in's (register_certified_zeno).
std::map<std::string, CertifiedZenoProvider, std::less<>>& providers() {
  static std::map<std::string, CertifiedZenoProvider, std::less<>> p = {
      {"tabuada", tabuada_provider}, {"event", certified_event_bound}};
  return p;
}

// An upper bound of ‖M‖₂ = sqrt(λ_max(MᵀM)) for a matrix of doubles taken exactly: the SVD's
// estimate s, enlarged, proved by c² I − MᵀM being positive definite (Arb's Cholesky certifies
// it); else ‖M‖_F, which is never below.
double norm2_upper_exact(const Eigen::MatrixXd& m) {
  const arb::Matrix M = arb::from_eigen(m);
  const arb::Matrix MtM = arb::product(arb::transpose(M), M);
  const double s = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()(0);
  const double c = s * (1 + 0x1p-30) + 0x1p-60;
  arb::Matrix D(MtM.rows(), MtM.cols()), L(MtM.rows(), MtM.cols());
  Ball cc(c);
  arb_mul(cc.get(), cc.get(), cc.get(), kPrec);
  for (slong i = 0; i < D.rows(); ++i)
    for (slong j = 0; j < D.cols(); ++j) {
      arb_neg(D.at(i, j), MtM.at(i, j));
      if (i == j) arb_add(D.at(i, j), D.at(i, j), cc.get(), kPrec);
    }
  if (arb_mat_cho(L.get(), D.get(), kPrec)) return c;
  Ball f;
  for (slong i = 0; i < MtM.rows(); ++i) arb_add(f.get(), f.get(), MtM.at(i, i), kPrec);
  arb_sqrt(f.get(), f.get(), kPrec);
  return arb::upper(f.get());
}

// An upper bound of ‖M‖₂ over every M in a ball matrix: ‖mid‖₂ + ‖rad‖_F.
double norm2_upper(const arb::Matrix& m) {
  Eigen::MatrixXd mid(m.rows(), m.cols());
  Ball radf;
  for (slong i = 0; i < m.rows(); ++i)
    for (slong j = 0; j < m.cols(); ++j) {
      double md = 0.0, rd = 0.0;
      arb::mid_rad(m.at(i, j), md, rd);
      mid(i, j) = md;
      Ball r2(rd);
      arb_mul(r2.get(), r2.get(), r2.get(), kPrec);
      arb_add(radf.get(), radf.get(), r2.get(), kPrec);
    }
  arb_sqrt(radf.get(), radf.get(), kPrec);
  Ball total(norm2_upper_exact(mid));
  arb_add(total.get(), total.get(), radf.get(), kPrec);
  return arb::upper(total.get());
}

std::optional<CertifiedZenoBound> tabuada_provider(const core::Scenario& s, double) {
  const std::optional<core::TabuadaLoop> loop = core::tabuada_loop(s);
  if (!loop) return std::nullopt;
  std::optional<CertifiedZenoBound> tau = certified_tabuada_tau(
      loop->A, loop->B, loop->k_q, loop->k_v, s.parameters.number("trigger.tabuada.sigma"));
  // The policy checks every T, which can only lengthen an interval: at least T by construction.
  if (tau && s.measurement.T > tau->bound) {
    tau->bound = s.measurement.T;
    tau->basis = "T (checks at sample instants), above " + tau->basis;
  }
  return tau;
}

}  // namespace

std::optional<CertifiedZenoBound> certified_tabuada_tau(const Eigen::MatrixXd& A,
                                                        const Eigen::VectorXd& B, double k_q,
                                                        double k_v, double sigma) {
  const arb::ThreadCacheCleanup cleanup;
  const Eigen::Index n = A.rows();
  // A + BK and BK in balls: each product b_i k_j rounded outwards, not in double.
  arb::Matrix Ab = arb::from_decimals(A), Bb = arb::from_decimals(B);
  Eigen::MatrixXd kk(1, 2);
  kk << k_q, k_v;
  const arb::Matrix Kb = arb::from_decimals(kk);
  arb::Matrix BK(n, n), ABK(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c) {
      if (c < 2) arb_mul(BK.at(r, c), Bb.at(r, 0), Kb.at(0, c), kPrec);
      arb_add(ABK.at(r, c), Ab.at(r, c), BK.at(r, c), kPrec);
    }
  const double a = norm2_upper(ABK);
  double b = norm2_upper(BK);
  if (!(std::isfinite(a) && std::isfinite(b) && a > 0)) return std::nullopt;
  // τ(a, b) at a = b is a limit the ball formula cannot take: a larger b keeps the bound.
  if (std::fabs(a - b) <= 0x1p-20 * a) b = a * (1 + 0x1p-19);
  Eigen::MatrixXd sg(1, 1);
  sg << sigma;
  const arb::Matrix sigma_ball = arb::from_decimals(sg);
  const arb_srcptr sgm = sigma_ball.at(0, 0);
  Ball A_(a), B_(b), num, den, t;
  arb_add_si(num.get(), sgm, 1, kPrec);  // a (1 + σ)
  arb_mul(num.get(), num.get(), A_.get(), kPrec);
  arb_mul(den.get(), B_.get(), sgm, kPrec);  // a + b σ
  arb_add(den.get(), den.get(), A_.get(), kPrec);
  arb_div(t.get(), num.get(), den.get(), kPrec);
  arb_log(t.get(), t.get(), kPrec);
  Ball diff;
  arb_sub(diff.get(), A_.get(), B_.get(), kPrec);
  arb_div(t.get(), t.get(), diff.get(), kPrec);
  const double tau = arb::lower(t.get());
  if (!(tau > 0)) return std::nullopt;
  CertifiedZenoBound out;
  out.bound = tau;
  out.basis = fmt::format(
      "Tabuada 2007's tau, certified: ln(a(1+sigma)/(a+b sigma))/(a-b) >= {:.9g} "
      "s at a = {:.9g} >= |A+BK|, b = {:.9g} >= |BK| (upper bounds proved in "
      "ball arithmetic; tau falls as a or b grows: docs/certification.md)",
      tau, a, b);
  return out;
}

std::optional<CertifiedZenoBound> certified_zeno_bound(const core::Scenario& s,
                                                       double certify_step) {
  const auto it = providers().find(s.trigger.policy);
  if (it == providers().end()) {
    if (!(certify_step > 0)) return std::nullopt;
    CertifiedZenoBound none;
    none.not_certifiable = fmt::format(
        "trigger.policy {}: no certified inter-event bound is known for it "
        "(docs/certification.md)",
        s.trigger.policy);
    return none;
  }
  return it->second(s, certify_step);
}

bool register_certified_zeno(std::string_view policy, CertifiedZenoProvider provider) {
  if (provider == nullptr) {
    const auto it = providers().find(policy);
    if (it != providers().end()) providers().erase(it);
    return true;
  }
  providers()[std::string(policy)] = provider;
  return true;
}

}  // namespace platoon::proofs
