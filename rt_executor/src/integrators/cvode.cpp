// `cvode`: SUNDIALS CVODE (docs/model.md §11), one instance per vehicle. CVodeSetStopTime at
// the vehicle's next event and CVodeReInit after every event that changed its right-hand side
// (the SUNDIALS cvDisc example): a multistep method must not carry its history across a jump.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "builtin.hpp"
#include "platoon/rt_executor/fast_nvector.hpp"

namespace platoon::rt {

namespace {

// One checking helper for every SUNDIALS call: a failure names the function.
void check(int flag, const char* function, const std::string& hint = "") {
  if (flag >= 0) return;
  char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  const std::string text = name ? name : "?";
  std::free(name);
  throw std::runtime_error(std::string("SUNDIALS ") + function + " failed: " + text + " (" +
                           std::to_string(flag) + ")" + hint);
}
template <class P>
P* check_ptr(P* p, const char* function) {
  if (p == nullptr)
    throw std::runtime_error(std::string("SUNDIALS ") + function + " returned null");
  return p;
}

class Cvode;

// What the C right-hand side callback needs to reach the vehicle through the integrator.
struct RhsContext {
  Cvode* integrator;
  std::size_t index;
  const core::VehicleModel* model;
  const core::HeldInputs* held;
};

// RAII for one vehicle's CVODE memory, vector (wrapping the vehicle's own state array, so no
// copies), and linear/nonlinear solver.
class CvodeInstance {
 public:
  CvodeInstance(SUNContext ctx, const core::IntegratorSpec& spec, VehicleRuntime& v,
                const core::VehicleModel& m, RhsContext* rc, CVRhsFn f) {
    const sunindextype n = m.state_size();
    y_ = check_ptr(N_VMake_Serial(n, v.x.data(), ctx), "N_VMake_Serial");
    use_fast_serial_kernels(y_);  // before CVodeInit, so its clones inherit them
    mem_ = check_ptr(CVodeCreate(spec.method == core::CvodeMethod::adams ? CV_ADAMS : CV_BDF, ctx),
                     "CVodeCreate");
    check(CVodeInit(mem_, f, 0.0, y_), "CVodeInit");
    check(CVodeSStolerances(mem_, spec.rtol, spec.atol), "CVodeSStolerances");
    check(CVodeSetUserData(mem_, rc), "CVodeSetUserData");
    check(CVodeSetMaxStep(mem_, spec.h_max), "CVodeSetMaxStep");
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

  // Returns the steps taken.
  std::uint64_t advance(double t0, double t1, bool restart, IntegratorStats& stats) {
    if (restart) {
      check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
      ++stats.reinits;
      last_steps_ = 0;  // CVodeReInit zeroes the step counter
    }
    check(CVodeSetStopTime(mem_, t1), "CVodeSetStopTime");
    sunrealtype tret = t0;
    check(CVode(mem_, t1, y_, &tret, CV_NORMAL), "CVode",
          " between t = " + std::to_string(t0) + " and " + std::to_string(t1) +
              " s: the tolerances or the step cap may be too tight for this run "
              "(integrator.rtol, integrator.atol, integrator.h_max), or the run diverges; "
              "integrator.kind: rk4 has no step-size control to fail");
    long steps = 0;
    check(CVodeGetNumSteps(mem_, &steps), "CVodeGetNumSteps");
    const auto taken = static_cast<std::uint64_t>(steps - last_steps_);
    last_steps_ = steps;
    return taken;
  }

 private:
  void* mem_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  long last_steps_ = 0;
};

class Cvode final : public Integrator {
 public:
  Cvode(const core::PlatoonModel& pm, std::vector<VehicleRuntime>& vehicles,
        const core::IntegratorSpec& spec)
      : Integrator(pm, vehicles.size()), restart_(vehicles.size(), 1) {
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    contexts_.resize(vehicles.size());
    instances_.reserve(vehicles.size());
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      contexts_[i] = {this, i, &pm.vehicles[i], &vehicles[i].held};
      instances_.push_back(std::make_unique<CvodeInstance>(ctx_, spec, vehicles[i], pm.vehicles[i],
                                                           &contexts_[i], &f));
    }
  }
  ~Cvode() override {
    instances_.clear();
    if (ctx_) SUNContext_Free(&ctx_);
  }
  void held_changed(std::size_t i) noexcept override { restart_[i] = 1; }

 private:
  void do_advance(std::size_t i, const core::VehicleModel&, VehicleRuntime&, double t0,
                  double t1) override {
    stats_.steps += instances_[i]->advance(t0, t1, restart_[i] != 0, stats_);
    restart_[i] = 0;
  }
  static int f(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* c = static_cast<RhsContext*>(user);
    c->integrator->rhs(c->index, *c->model, *c->held, t, N_VGetArrayPointer(y),
                       N_VGetArrayPointer(ydot));
    return 0;
  }

  SUNContext ctx_ = nullptr;
  std::vector<char> restart_;  // per vehicle: its held values changed since the last segment
  std::vector<RhsContext> contexts_;
  std::vector<std::unique_ptr<CvodeInstance>> instances_;
};

class CvodeType final : public IntegratorType {
 public:
  std::string_view name() const noexcept override { return "cvode"; }
  std::string_view summary() const noexcept override {
    return "SUNDIALS CVODE (Adams or BDF), reinitialised at every event";
  }
  std::unique_ptr<Integrator> make(const core::PlatoonModel& pm,
                                   std::vector<VehicleRuntime>& vehicles,
                                   const core::IntegratorSpec& spec) const override {
    return std::make_unique<Cvode>(pm, vehicles, spec);
  }
};

}  // namespace

std::unique_ptr<IntegratorType> make_cvode_integrator_type() {
  return std::make_unique<CvodeType>();
}

}  // namespace platoon::rt
