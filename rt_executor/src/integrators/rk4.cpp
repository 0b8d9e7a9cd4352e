// `rk4`: the classic fourth-order Runge–Kutta method with a fixed step ≤ h_max (docs/model.md
// §11); the segment loop is FixedStepIntegrator's.
#include "../state_size.hpp"
#include "builtin.hpp"
#include "platoon/core/isa.hpp"

namespace platoon::rt {

namespace {

class Rk4 final : public FixedStepIntegrator<Rk4> {
 public:
  using FixedStepIntegrator::FixedStepIntegrator;

  // One step from t; stages 2 and 3 share t + h/2, so their time-only terms come from the
  // cache, as do stage 4's and the next step's stage 1 when their times agree exactly. The
  // body is compiled for SSE2 and AVX2 (core/isa.hpp: the same results bit for bit).
  void step(std::size_t i, const core::VehicleModel& m, const core::HeldInputs& held, double t,
            double h, double* x) {
    if (avx2_)
      step_avx2(i, m, held, t, h, x);
    else
      step_sse2(i, m, held, t, h, x);
  }

 private:
  // Size: the state size when known at compile time (with_state_size: loops without
  // remainders), or 0 for m.state_size().
  template <int Size>
  [[gnu::always_inline]] inline void step_body(std::size_t i, const core::VehicleModel& m,
                                               const core::HeldInputs& held, double t, double h,
                                               double* x) {
    const int size = Size != 0 ? Size : m.state_size();
    core::StateVector k1, k2, k3, k4, y;
    rhs(i, m, held, t, x, k1.data());
    stage_input(y, x, 0.5 * h, k1, size);
    rhs(i, m, held, t + 0.5 * h, y.data(), k2.data());
    stage_input(y, x, 0.5 * h, k2, size);
    rhs(i, m, held, t + 0.5 * h, y.data(), k3.data());
    stage_input(y, x, h, k3, size);
    rhs(i, m, held, t + h, y.data(), k4.data());
    combine(x, h, k1, k2, k3, k4, size);
  }
  // A stage's input y = x + a k (a = h/2 or h).
  [[gnu::always_inline]] static void stage_input(core::StateVector& y, const double* x, double a,
                                                 const core::StateVector& k, int size) noexcept {
    for (int j = 0; j < size; ++j) y[j] = x[j] + a * k[j];
  }
  // x ← x + h/6 (k1 + 2 k2 + 2 k3 + k4).
  [[gnu::always_inline]] static void combine(double* x, double h, const core::StateVector& k1,
                                             const core::StateVector& k2,
                                             const core::StateVector& k3,
                                             const core::StateVector& k4, int size) noexcept {
    for (int j = 0; j < size; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
  void step_sse2(std::size_t i, const core::VehicleModel& m, const core::HeldInputs& held, double t,
                 double h, double* x) {
    with_state_size(m.state_size(), [&](auto size) PLATOON_INLINE_LAMBDA {
      step_body<size()>(i, m, held, t, h, x);
    });
  }
  PLATOON_TARGET_AVX2 void step_avx2(std::size_t i, const core::VehicleModel& m,
                                     const core::HeldInputs& held, double t, double h, double* x) {
    with_state_size(m.state_size(), [&](auto size) PLATOON_INLINE_LAMBDA {
      step_body<size()>(i, m, held, t, h, x);
    });
  }

 public:
  // Steps of two vehicles in lockstep, stage by stage, so that each stage's two right-hand sides
  // are one rhs_two call (the paper family fuses them in AVX2 lanes). Every vehicle's operations
  // are step()'s, so the results are too.
  void step_two(std::size_t i, const core::VehicleModel& mi, const core::HeldInputs& heldi,
                double ti, double hi, double* xi, std::size_t j, const core::VehicleModel& mj,
                const core::HeldInputs& heldj, double tj, double hj, double* xj) {
    if (avx2_ && mi.state_size() == mj.state_size()) {
      step_two_avx2(i, mi, heldi, ti, hi, xi, j, mj, heldj, tj, hj, xj);
    } else {
      step(i, mi, heldi, ti, hi, xi);
      step(j, mj, heldj, tj, hj, xj);
    }
  }

 private:
  PLATOON_TARGET_AVX2 void step_two_avx2(std::size_t i, const core::VehicleModel& mi,
                                         const core::HeldInputs& heldi, double ti, double hi,
                                         double* xi, std::size_t j, const core::VehicleModel& mj,
                                         const core::HeldInputs& heldj, double tj, double hj,
                                         double* xj) {
    with_state_size(mi.state_size(), [&](auto size) PLATOON_INLINE_LAMBDA {
      step_two_body<size()>(i, mi, heldi, ti, hi, xi, j, mj, heldj, tj, hj, xj);
    });
  }
  // Both vehicles have one layout, of Size entries (0: known at run time only).
  template <int Size>
  [[gnu::always_inline]] inline void step_two_body(std::size_t i, const core::VehicleModel& mi,
                                                   const core::HeldInputs& heldi, double ti,
                                                   double hi, double* xi, std::size_t j,
                                                   const core::VehicleModel& mj,
                                                   const core::HeldInputs& heldj, double tj,
                                                   double hj, double* xj) {
    const int size = Size != 0 ? Size : mi.state_size();
    core::StateVector k1i, k2i, k3i, k4i, yi, k1j, k2j, k3j, k4j, yj;
    rhs_two(i, j, mi, mj, heldi, heldj, ti, tj, xi, xj, k1i.data(), k1j.data());
    stage_input(yi, xi, 0.5 * hi, k1i, size);
    stage_input(yj, xj, 0.5 * hj, k1j, size);
    rhs_two(i, j, mi, mj, heldi, heldj, ti + 0.5 * hi, tj + 0.5 * hj, yi.data(), yj.data(),
            k2i.data(), k2j.data());
    stage_input(yi, xi, 0.5 * hi, k2i, size);
    stage_input(yj, xj, 0.5 * hj, k2j, size);
    rhs_two(i, j, mi, mj, heldi, heldj, ti + 0.5 * hi, tj + 0.5 * hj, yi.data(), yj.data(),
            k3i.data(), k3j.data());
    stage_input(yi, xi, hi, k3i, size);
    stage_input(yj, xj, hj, k3j, size);
    rhs_two(i, j, mi, mj, heldi, heldj, ti + hi, tj + hj, yi.data(), yj.data(), k4i.data(),
            k4j.data());
    combine(xi, hi, k1i, k2i, k3i, k4i, size);
    combine(xj, hj, k1j, k2j, k3j, k4j, size);
  }
  bool avx2_ = core::avx2();
};

class Rk4Type final : public IntegratorType {
 public:
  std::string_view name() const noexcept override { return "rk4"; }
  std::string_view summary() const noexcept override {
    return "classic Runge-Kutta 4, fixed step <= h_max, each segment split evenly";
  }
  std::unique_ptr<Integrator> make(const core::PlatoonModel& pm,
                                   std::vector<VehicleRuntime>& vehicles,
                                   const core::IntegratorSpec& spec) const override {
    return std::make_unique<Rk4>(pm, vehicles.size(), spec.h_max);
  }
};

}  // namespace

std::unique_ptr<IntegratorType> make_rk4_integrator_type() {
  return std::make_unique<Rk4Type>();
}

}  // namespace platoon::rt
