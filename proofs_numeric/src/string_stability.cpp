#include "platoon/proofs_numeric/string_stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "platoon/rt_executor/executor.hpp"

namespace platoon::proofs {

using cd = std::complex<double>;

std::optional<CaccLoop> cacc_loop(const core::Scenario& s) {
  const std::string& f = s.controller.family;
  if (f != "cacc" && f != "acc") return std::nullopt;
  CaccLoop l;
  l.k_p = s.parameters.number("controller.cacc.k_p");
  l.k_d = s.parameters.number("controller.cacc.k_d");
  l.h = s.parameters.number("controller.cacc.h");
  l.tau = s.parameters.number("plant.tau");
  l.theta = s.channel.delay;
  l.T_sensor = s.measurement.T;
  l.T_hold = s.trigger.policy == "periodic" ? s.trigger.T_p : 0.0;
  l.feedforward = f == "cacc";
  return l;
}

namespace {

// Z_T(jω) = (1 − e^{−jωT})/(jωT), the fundamental of a sample-and-hold of period T.
cd hold(double T, cd s) {
  if (T <= 0.0) return 1.0;
  return (1.0 - std::exp(-s * T)) / (s * T);
}

}  // namespace

std::complex<double> cacc_gamma(const CaccLoop& l, double omega) {
  const cd s(0.0, omega);
  const cd G = 1.0 / (s * s * (l.tau * s + 1.0));
  const cd K = l.k_p + l.k_d * s;
  const cd H = 1.0 + l.h * s;
  const cd D = l.feedforward ? std::exp(-s * l.theta) : cd(0.0);
  const cd Zr = hold(l.T_sensor, s), Zu = hold(l.T_hold, s);
  // ξ_i H = K (Z_r G U_{i−1} − (Z_r + hs) G U_i) + D U_{i−1},  U_i = Z_u ξ_i  (docs/model.md §13)
  return Zu * (K * Zr * G + D) / (H + Zu * K * G * (Zr + l.h * s));
}

PeakGain cacc_peak_gain(const CaccLoop& loop) {
  PeakGain best;
  const int n = 2000;
  const double lo = std::log(1e-3), hi = std::log(1e2);
  int k_best = 0;
  for (int k = 0; k <= n; ++k) {
    const double w = std::exp(lo + (hi - lo) * k / n);
    const double g = std::abs(cacc_gamma(loop, w));
    if (g > best.gain) best = {g, w}, k_best = k;
  }
  // Golden-section refinement between the neighbours of the grid maximum.
  double a = lo + (hi - lo) * std::max(0, k_best - 1) / n;
  double b = lo + (hi - lo) * std::min(n, k_best + 1) / n;
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 60; ++it) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (std::abs(cacc_gamma(loop, std::exp(c))) > std::abs(cacc_gamma(loop, std::exp(d))))
      b = d;
    else
      a = c;
  }
  const double w = std::exp((a + b) / 2.0), g = std::abs(cacc_gamma(loop, w));
  if (g > best.gain) best = {g, w};
  return best;
}

double cacc_min_headway(CaccLoop loop) {
  auto stable = [&](double h) {
    loop.h = h;
    return cacc_peak_gain(loop).gain <= 1.0 + 1e-9;
  };
  double lo = 0.0, hi = 20.0;
  if (stable(lo)) return 0.0;
  if (!stable(hi)) return NAN;
  while (hi - lo > 1e-4) {
    const double mid = (lo + hi) / 2.0;
    (stable(mid) ? hi : lo) = mid;
  }
  return hi;
}

double MeasuredGain::max_gain() const {
  double g = 0.0;
  for (const double x : pair_gain) g = std::max(g, x);
  return finite ? g : NAN;
}

namespace {

// Σ v_i(t_k) e^{−jωt_k} over the samples in [t0, t1), and Σ v_i, Σ e^{−jωt_k}, to remove the mean.
class AmplitudeSink final : public rt::Sink {
 public:
  AmplitudeSink(std::size_t n, double omega, double t0, double t1)
      : omega_(omega), t0_(t0), t1_(t1), sum_(n), mean_(n, 0.0) {}
  bool wants_samples() const override { return true; }
  void on_sample(const rt::RunView& v) override {
    if (v.t < t0_ || v.t >= t1_) return;
    const cd e = std::exp(cd(0.0, -omega_ * v.t));
    basis_ += e;
    ++count_;
    for (std::size_t i = 0; i < sum_.size(); ++i) {
      const double speed = v.state(i, 0, core::slot::v);
      finite_ = finite_ && std::isfinite(speed);
      sum_[i] += speed * e;
      mean_[i] += speed;
    }
  }
  double amplitude(std::size_t i) const {
    const double m = mean_[i] / static_cast<double>(count_);
    return std::abs(sum_[i] - m * basis_);
  }
  bool finite() const { return finite_ && count_ > 0; }

 private:
  double omega_, t0_, t1_;
  std::vector<cd> sum_;
  std::vector<double> mean_;
  cd basis_ = 0.0;
  std::size_t count_ = 0;
  bool finite_ = true;
};

}  // namespace

MeasuredGain measure_gain(const core::Scenario& base, double omega, double amplitude) {
  core::Scenario s = base;
  const double period = 2.0 * std::numbers::pi / omega;
  const double periods = std::ceil(std::max(2.0, 20.0 / period));
  const double t0 = core::settle_time(s), t1 = t0 + periods * period;
  // The end on the nanosecond grid the validation asks for; the window ends at t1 regardless.
  s.duration = std::ceil((t1 + s.measurement.T) * 1e3) / 1e3;
  s.reference_x.segments = {
      {core::SpeedSegment::Kind::sine, s.duration + 1.0, 0.0, amplitude, omega}};
  rt::Executor ex(s);
  AmplitudeSink sink(s.vehicles.size(), omega, t0, t1);
  const rt::RunResult res = ex.run(sink);
  MeasuredGain g;
  g.omega = omega;
  g.finite = sink.finite() && !res.divergence;
  for (std::size_t i = 1; i < s.vehicles.size(); ++i)
    g.pair_gain.push_back(sink.amplitude(i) / sink.amplitude(i - 1));
  return g;
}

std::vector<double> default_sweep_omegas() {
  return {0.1, 0.2, 0.5, 1.0, 2.0, 5.0};
}

}  // namespace platoon::proofs
