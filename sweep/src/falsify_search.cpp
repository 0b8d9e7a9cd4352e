// The falsifier's objective (one run, one claim) and its search: a global phase of counter-based
// draws on the threads, then local searches with NLopt's derivative-free methods from the best
// of them, side by side (docs/falsify.md).
#include "falsify_search.hpp"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "platoon/core/error.hpp"
#include "platoon/core/interrupt.hpp"
#include "platoon/core/noise.hpp"
#include "platoon/core/output_bound.hpp"
#include "platoon/proofs_numeric/verification.hpp"

namespace platoon::sweep {

namespace {

bool selected(const FalsifySpec& spec, const std::string& what) {
  return spec.target.empty() || what == spec.target || what.rfind(spec.target + ":", 0) == 0;
}

}  // namespace

Evaluation evaluate(const FalsifySpec& spec, const std::vector<double>& x) {
  Evaluation e;
  e.x = x;
  core::Scenario s;
  try {
    s = falsify_scenario(spec, x);
  } catch (const core::InputError& err) {  // not an admissible input: no counterexample
    e.status = "invalid";
    e.margin = INFINITY;
    e.detail = err.what();
    return e;
  }
  if (spec.claim == "bounds" && !spec.target.empty())  // the others would be checked for nothing
    std::erase_if(s.metrics.bounds, [&](const core::OutputBound& b) {
      return b.name != spec.target && spec.target.rfind(b.name + ":", 0) != 0;
    });
  proofs::Report rep;
  try {
    rep = proofs::verify_claims(s, {spec.claim});
  } catch (const core::InputError& err) {  // refused by the run (its recording's size): as above
    e.status = "invalid";
    e.margin = INFINITY;
    e.detail = err.what();
    return e;
  }
  if (rep.result.divergence) {  // a counterexample whatever the claim
    const rt::Divergence& d = *rep.result.divergence;
    e.status = "diverged";
    e.margin = -INFINITY;
    e.vehicle = d.vehicle;
    e.time = d.t;
    e.detail = d.message();
    return e;
  }
  bool any = false;
  for (const proofs::Verdict& v : rep.verdicts) {
    if (!v.asserted || !selected(spec, v.what)) continue;
    // The margin's sign is the verdict's: one that fails on a condition beside its bound (a
    // reversed spacing, no sample in a window) counts as just below 0, one that passes within
    // its tolerance as 0. NaN never passes.
    double m = std::isnan(v.margin) ? -INFINITY : v.margin;
    m = v.pass ? std::max(m, 0.0) : std::min(m, -std::numeric_limits<double>::denorm_min());
    if (!any || m < e.margin) {
      e.margin = m;
      e.what = v.what;
      e.vehicle = v.vehicle;
      e.time = v.time;
      e.detail = v.detail;
    }
    any = true;
  }
  if (!any) {
    e.status = "invalid";
    e.margin = INFINITY;
    e.detail = fmt::format("claim {} gave no asserted verdict{}", spec.claim,
                           spec.target.empty() ? "" : " named " + spec.target);
  }
  return e;
}

namespace detail {

namespace {

using Point = std::vector<double>;

// What the optimiser sees: the margin, with the two infinities as large finite values (an
// inadmissible point is far up, a divergence far down) so that its models stay finite.
double objective(double margin) {
  constexpr double kFar = 1e12;
  return std::isfinite(margin) ? margin : margin > 0 ? kFar : -kFar;
}

// Thrown in a search when another has failed: it stops at its next evaluation.
struct Abandoned {};

class Search {
 public:
  Search(const FalsifySpec& spec, const History& known, const EvaluationRecord& record)
      : spec_(spec), known_(known), record_(record) {}

  std::atomic<bool> stop{false};  // set when one task failed: the others stop too
  std::vector<int> results;       // NLopt's return code of each local search

  Evaluation at(int start, int k, Point x) {
    if (stop) throw Abandoned{};
    for (std::size_t d = 0; d < x.size(); ++d)  // a method that steps out is held to the box
      x[d] = std::clamp(x[d], spec_.lower(d), spec_.upper(d));
    if (const auto it = known_.find({start, k}); it != known_.end()) {
      if (it->second.x != x)
        throw core::InputError(
            "--resume", fmt::format("history.jsonl's evaluation (start {}, k {}) is at another "
                                    "point than this search reaches: it is not this spec's "
                                    "history (or another platoon's); start a new --out",
                                    start, k));
      record_(it->second, true);
      return it->second;
    }
    core::throw_if_interrupted();
    Evaluation e = evaluate(spec_, x);
    e.start = start;
    e.k = k;
    record_(e, false);
    return e;
  }

  // Point k of the global phase: the first `corners` are random corners of the box (each
  // coordinate at its lower or upper end with probability 1/2, as Breach's global Nelder-Mead
  // starts), the others uniform in it; both from the counter-based draw of (seed, k, d).
  Point global_point(int k) const {
    Point x(spec_.dimension());
    const bool corner = k < spec_.corners;
    for (std::size_t d = 0; d < x.size(); ++d) {
      const double u = core::unit_uniform(
          core::counter_hash(spec_.seed, core::Stream::sweep, static_cast<std::uint64_t>(k), 2, d));
      x[d] = corner ? (u < 0.5 ? spec_.lower(d) : spec_.upper(d))
                    : spec_.lower(d) + (spec_.upper(d) - spec_.lower(d)) * u;
    }
    return x;
  }

  std::vector<Evaluation> local(int start, const Point& x0);

 private:
  const FalsifySpec& spec_;
  const History& known_;
  const EvaluationRecord& record_;
};

struct LocalRun {
  Search* search;
  int start;
  std::vector<Evaluation> evaluations;
  nlopt_opt opt;
  std::exception_ptr error;
};

double local_objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto* run = static_cast<LocalRun*>(data);
  try {
    const int k = static_cast<int>(run->evaluations.size());
    run->evaluations.push_back(run->search->at(run->start, k, Point(x, x + n)));
    return objective(run->evaluations.back().margin);
  } catch (...) {  // no exception crosses NLopt's C frames: stop it, rethrow after
    run->error = std::current_exception();
    nlopt_force_stop(run->opt);
    return 0.0;
  }
}

nlopt_algorithm algorithm(LocalMethod m) {
  switch (m) {
    case LocalMethod::bobyqa:
      return NLOPT_LN_BOBYQA;
    case LocalMethod::cobyla:
      return NLOPT_LN_COBYLA;
    case LocalMethod::neldermead:
      return NLOPT_LN_NELDERMEAD;
    case LocalMethod::sbplx:
      return NLOPT_LN_SBPLX;
  }
  return NLOPT_LN_BOBYQA;
}

std::vector<Evaluation> Search::local(int start, const Point& x0) {
  const unsigned n = static_cast<unsigned>(x0.size());
  LocalRun run{this, start, {}, nlopt_create(algorithm(spec_.local), n), nullptr};
  if (!run.opt) throw std::runtime_error("NLopt could not create its optimiser");
  Point lo(n), hi(n), step(n), x = x0;
  for (unsigned d = 0; d < n; ++d) {
    lo[d] = spec_.lower(d);
    hi[d] = spec_.upper(d);
    step[d] = 0.25 * (hi[d] - lo[d]);  // the first steps span a quarter of each range
  }
  // The budget is spent where the margin still moves: no tolerance but NLopt's relative step
  // tolerance 1e-9 (xtol_rel) stops a search before its share.
  const bool set = nlopt_set_lower_bounds(run.opt, lo.data()) > 0 &&
                   nlopt_set_upper_bounds(run.opt, hi.data()) > 0 &&
                   nlopt_set_initial_step(run.opt, step.data()) > 0 &&
                   nlopt_set_min_objective(run.opt, local_objective, &run) > 0 &&
                   nlopt_set_maxeval(run.opt, spec_.local_budget(start)) > 0 &&
                   nlopt_set_xtol_rel(run.opt, 1e-9) > 0;
  if (!set) {
    nlopt_destroy(run.opt);
    throw std::runtime_error("NLopt refused the local search's settings");
  }
  double f = 0.0;
  const nlopt_result code = nlopt_optimize(run.opt, x.data(), &f);
  nlopt_destroy(run.opt);
  if (run.error) std::rethrow_exception(run.error);
  results[static_cast<std::size_t>(start)] = code;
  return std::move(run.evaluations);
}

// Runs f(0), …, f(n − 1) on `jobs` threads; the first exception stops the others and is
// rethrown.
template <class F>
void on_threads(int n, int jobs, std::atomic<bool>& stop, const F& f) {
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (int i; !stop && (i = next++) < n;) try {
        f(i);
      } catch (const Abandoned&) {  // another task's error, recorded there
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min(jobs, n); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::vector<Evaluation> search(const FalsifySpec& spec, const History& known, int jobs,
                               const EvaluationRecord& record, std::vector<int>* nlopt_results) {
  Search s(spec, known, record);
  std::vector<Evaluation> global(static_cast<std::size_t>(spec.global));
  s.results.assign(static_cast<std::size_t>(spec.starts), 0);
  on_threads(spec.global, jobs, s.stop,
             [&](int k) { global[static_cast<std::size_t>(k)] = s.at(-1, k, s.global_point(k)); });
  std::vector<int> order(global.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return global[static_cast<std::size_t>(a)].margin < global[static_cast<std::size_t>(b)].margin;
  });
  std::vector<std::vector<Evaluation>> locals(static_cast<std::size_t>(spec.starts));
  on_threads(spec.starts, jobs, s.stop, [&](int i) {
    const auto idx = static_cast<std::size_t>(i);
    locals[idx] = s.local(i, global[static_cast<std::size_t>(order[idx])].x);
  });
  std::vector<Evaluation> all = std::move(global);
  for (auto& l : locals) all.insert(all.end(), l.begin(), l.end());
  if (nlopt_results) *nlopt_results = s.results;
  return all;
}

const Evaluation& worst_of(const std::vector<Evaluation>& all) {
  std::size_t w = 0;
  for (std::size_t i = 1; i < all.size(); ++i)
    if (all[i].margin < all[w].margin) w = i;
  return all.at(w);
}

}  // namespace detail

}  // namespace platoon::sweep
