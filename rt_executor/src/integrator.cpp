#include "platoon/rt_executor/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "platoon/rt_executor/fast_nvector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace platoon::rt {

namespace {

class Rk4 final : public Integrator {
 public:
  Rk4(const core::ReferenceTrajectory& ref, double h_max, std::size_t vehicles)
      : ref_(ref), h_max_(h_max), cache_(vehicles) {}

  void advance(std::size_t i, const core::VehicleModel& m, VehicleRuntime& v, double t0,
               double t1) override {
    const double span = t1 - t0;
    // ⌈span/h_max⌉ even steps; the 1e-9 keeps an exact multiple from gaining a step to rounding.
    const long n = std::max(1L, static_cast<long>(std::ceil(span / h_max_ - 1e-9)));
    const double h = span / static_cast<double>(n);
    const int size = m.state_size();
    double* x = v.x.data();
    core::StateVector k1, k2, k3, k4, y;
    // The time-only terms are shared by stages 2 and 3 and, when the times agree exactly, by
    // stage 4 and the next step's stage 1 (also across segments, for the disturbance).
    core::TimeTermsCache& tt = cache_[i];
    tt.held_changed();
    const auto rhs = [&](double t, const double* state, double* out) {
      tt.update(m, ref_, v.held, t);
      core::vehicle_rhs(m, v.held, tt, state, out);
    };
    for (long s = 0; s < n; ++s) {
      const double t = t0 + h * static_cast<double>(s);
      rhs(t, x, k1.data());
      for (int j = 0; j < size; ++j) y[j] = x[j] + 0.5 * h * k1[j];
      rhs(t + 0.5 * h, y.data(), k2.data());
      for (int j = 0; j < size; ++j) y[j] = x[j] + 0.5 * h * k2[j];
      rhs(t + 0.5 * h, y.data(), k3.data());
      for (int j = 0; j < size; ++j) y[j] = x[j] + h * k3[j];
      rhs(t + h, y.data(), k4.data());
      for (int j = 0; j < size; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    stats_.steps += static_cast<std::uint64_t>(n);
    stats_.rhs_evals += 4 * static_cast<std::uint64_t>(n);
  }
  const IntegratorStats& stats() const noexcept override { return stats_; }

 private:
  const core::ReferenceTrajectory& ref_;
  double h_max_;
  std::vector<core::TimeTermsCache> cache_;  // per vehicle
  IntegratorStats stats_;
};

// One checking helper for every SUNDIALS call: a failure names the function (STYLE.md).
void check(int flag, const char* function) {
  if (flag < 0)
    throw std::runtime_error(std::string("SUNDIALS ") + function + " failed: " +
                             CVodeGetReturnFlagName(flag) + " (" + std::to_string(flag) + ")");
}
template <class P>
P* check_ptr(P* p, const char* function) {
  if (p == nullptr)
    throw std::runtime_error(std::string("SUNDIALS ") + function + " returned null");
  return p;
}

struct RhsContext {
  const core::VehicleModel* model;
  const core::ReferenceTrajectory* ref;
  const core::HeldInputs* held;
  IntegratorStats* stats;
  core::TimeTermsCache time_terms;  // the corrector iterations evaluate at one t repeatedly
};

int cvode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<RhsContext*>(user);
  c->time_terms.update(*c->model, *c->ref, *c->held, t);
  core::vehicle_rhs(*c->model, *c->held, c->time_terms, N_VGetArrayPointer(y),
                    N_VGetArrayPointer(ydot));
  ++c->stats->rhs_evals;
  return 0;
}

// RAII for one vehicle's CVODE memory, vector (wrapping the vehicle's own state array, so no
// copies), and linear/nonlinear solver.
class CvodeInstance {
 public:
  CvodeInstance(SUNContext ctx, const core::IntegratorSpec& spec, double h_max, VehicleRuntime& v,
                const core::VehicleModel& m, RhsContext* rc)
      : rc_(rc) {
    const sunindextype n = m.state_size();
    y_ = check_ptr(N_VMake_Serial(n, v.x.data(), ctx), "N_VMake_Serial");
    use_fast_serial_kernels(y_);  // before CVodeInit, so its clones inherit them
    mem_ = check_ptr(CVodeCreate(spec.method == core::CvodeMethod::adams ? CV_ADAMS : CV_BDF, ctx),
                     "CVodeCreate");
    check(CVodeInit(mem_, cvode_rhs, 0.0, y_), "CVodeInit");
    check(CVodeSStolerances(mem_, spec.rtol, spec.atol), "CVodeSStolerances");
    check(CVodeSetUserData(mem_, rc), "CVodeSetUserData");
    check(CVodeSetMaxStep(mem_, h_max), "CVodeSetMaxStep");
    check(CVodeSetMaxNumSteps(mem_, 100000), "CVodeSetMaxNumSteps");
    if (spec.method == core::CvodeMethod::adams) {
      nls_ = check_ptr(SUNNonlinSol_FixedPoint(y_, 0, ctx), "SUNNonlinSol_FixedPoint");
      check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    } else {
      A_ = check_ptr(SUNDenseMatrix(n, n, ctx), "SUNDenseMatrix");
      ls_ = check_ptr(SUNLinSol_Dense(y_, A_, ctx), "SUNLinSol_Dense");
      check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    }
  }
  ~CvodeInstance() {
    if (mem_) CVodeFree(&mem_);
    if (nls_) SUNNonlinSolFree(nls_);
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
    if (y_) N_VDestroy(y_);
  }
  CvodeInstance(const CvodeInstance&) = delete;
  CvodeInstance& operator=(const CvodeInstance&) = delete;

  void advance(VehicleRuntime& v, double t0, double t1, IntegratorStats& stats) {
    rc_->time_terms.held_changed();
    if (v.dirty) {
      // The held values changed at t0: the solution's history is no longer smooth there.
      check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
      ++stats.reinits;
      v.dirty = false;
      last_steps_ = 0;  // CVodeReInit zeroes the step counter
    }
    check(CVodeSetStopTime(mem_, t1), "CVodeSetStopTime");
    sunrealtype tret = t0;
    check(CVode(mem_, t1, y_, &tret, CV_NORMAL), "CVode");
    long steps = 0;
    check(CVodeGetNumSteps(mem_, &steps), "CVodeGetNumSteps");
    stats.steps += static_cast<std::uint64_t>(steps - last_steps_);
    last_steps_ = steps;
  }

 private:
  void* mem_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  RhsContext* rc_;
  long last_steps_ = 0;
};

class Cvode final : public Integrator {
 public:
  Cvode(const core::PlatoonModel& pm, std::vector<VehicleRuntime>& vehicles,
        const core::IntegratorSpec& spec, double h_max) {
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    contexts_.resize(vehicles.size());
    instances_.reserve(vehicles.size());
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      contexts_[i] = {&pm.vehicles[i], &pm.reference, &vehicles[i].held, &stats_, {}};
      instances_.push_back(std::make_unique<CvodeInstance>(ctx_, spec, h_max, vehicles[i],
                                                           pm.vehicles[i], &contexts_[i]));
    }
  }
  ~Cvode() override {
    instances_.clear();
    if (ctx_) SUNContext_Free(&ctx_);
  }
  void advance(std::size_t i, const core::VehicleModel&, VehicleRuntime& v, double t0,
               double t1) override {
    instances_[i]->advance(v, t0, t1, stats_);
  }
  const IntegratorStats& stats() const noexcept override { return stats_; }

 private:
  SUNContext ctx_ = nullptr;
  std::vector<RhsContext> contexts_;
  std::vector<std::unique_ptr<CvodeInstance>> instances_;
  IntegratorStats stats_;
};

}  // namespace

std::unique_ptr<Integrator> make_rk4(const core::ReferenceTrajectory& ref, double h_max,
                                     std::size_t vehicles) {
  return std::make_unique<Rk4>(ref, h_max, vehicles);
}

std::unique_ptr<Integrator> make_cvode(const core::PlatoonModel& pm,
                                       std::vector<VehicleRuntime>& vehicles,
                                       const core::IntegratorSpec& spec, double h_max) {
  return std::make_unique<Cvode>(pm, vehicles, spec, h_max);
}

}  // namespace platoon::rt
