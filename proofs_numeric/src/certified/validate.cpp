// validate(LinearReachProblem): every problem a core::InputError naming the field as the
// certification spec spells it (docs/certification.md), with the allowed range.
#include <fmt/format.h>

#include <cmath>
#include <set>

#include "platoon/core/error.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"

namespace platoon::proofs {

namespace {

using core::InputError;

void finite_entries(const Eigen::MatrixXd& m, const std::string& field) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        throw InputError(fmt::format("{}[{}][{}]", field, i, j), "must be a finite number");
}

// Empty, or of mid's shape with finite entries >= 0.
void radius_entries(const Eigen::MatrixXd& r, const Eigen::MatrixXd& mid,
                    const std::string& field) {
  if (r.size() == 0) return;
  if (r.rows() != mid.rows() || r.cols() != mid.cols())
    throw InputError(field, fmt::format("must be empty or {} × {}, got {} × {}", mid.rows(),
                                        mid.cols(), r.rows(), r.cols()));
  finite_entries(r, field);
  for (Eigen::Index i = 0; i < r.rows(); ++i)
    for (Eigen::Index j = 0; j < r.cols(); ++j)
      if (!(r(i, j) >= 0.0))
        throw InputError(fmt::format("{}[{}][{}]", field, i, j), "must be >= 0");
}

void box(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, Eigen::Index size,
         const std::string& field, const char* what) {
  if (lo.size() != size || hi.size() != size)
    throw InputError(field, fmt::format("needs lo and hi of {} entries ({}), got {} and {}", size,
                                        what, lo.size(), hi.size()));
  for (Eigen::Index i = 0; i < size; ++i) {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !std::isfinite(hi[i] - lo[i]))
      throw InputError(fmt::format("{}.lo[{}]", field, i),
                       "must be finite, as hi and hi − lo: a certified bound needs a bounded " +
                           std::string(what));
    if (!(lo[i] <= hi[i]))
      throw InputError(fmt::format("{}.lo[{}]", field, i),
                       fmt::format("must be <= hi ({}), got {}", hi[i], lo[i]));
  }
}

}  // namespace

void validate(const LinearReachProblem& p) {
  if (!(std::isfinite(p.duration) && p.duration > 0 && p.duration <= 1e6))
    throw InputError("duration", fmt::format("must be in (0, 1e6] s, got {}", p.duration));
  if (p.steps < 1 || p.steps > 200000)
    throw InputError("step",
                     fmt::format("needs 1 to 200000 steps over the duration, got {}", p.steps));
  if (p.modes.empty() || p.modes.size() > 16)
    throw InputError("modes", fmt::format("needs 1 to 16 modes, got {}", p.modes.size()));
  const Eigen::Index n = p.modes[0].A.rows(), m = p.modes[0].B.cols();
  if (n < 1 || n > 64)
    throw InputError("modes." + p.modes[0].name + ".A",
                     fmt::format("needs 1 to 64 rows (the state), got {}", n));
  if (m < 1 || m > 16)
    throw InputError("modes." + p.modes[0].name + ".B",
                     fmt::format("needs 1 to 16 columns (the inputs), got {}", m));
  for (const LinearMode& mode : p.modes) {
    const std::string f = "modes." + mode.name;
    if (mode.A.rows() != n || mode.A.cols() != n)
      throw InputError(f + ".A", fmt::format("must be {0} × {0} like every mode's, got {1} × {2}",
                                             n, mode.A.rows(), mode.A.cols()));
    if (mode.B.rows() != n || mode.B.cols() != m)
      throw InputError(f + ".B", fmt::format("must be {} × {} like every mode's, got {} × {}", n, m,
                                             mode.B.rows(), mode.B.cols()));
    finite_entries(mode.A, f + ".A");
    finite_entries(mode.B, f + ".B");
    radius_entries(mode.A_radius, mode.A, f + ".A_radius");
    radius_entries(mode.B_radius, mode.B, f + ".B_radius");
  }
  if (p.schedule.empty() || p.schedule.front().start != 0.0)
    throw InputError("schedule", "needs a first entry at start 0");
  for (std::size_t i = 0; i < p.schedule.size(); ++i) {
    const ModeSwitch& s = p.schedule[i];
    const std::string f = fmt::format("schedule[{}]", i);
    if (s.mode < 0 || s.mode >= static_cast<int>(p.modes.size()))
      throw InputError(f + ".mode", "names no mode");
    if (!(std::isfinite(s.start) && s.start >= 0 && s.start < p.duration))
      throw InputError(f + ".start",
                       fmt::format("must be in [0, duration = {}) s, got {}", p.duration, s.start));
    if (i > 0 && !(s.start > p.schedule[i - 1].start))
      throw InputError(f + ".start", "must be after the entry before it");
    // On the grid exactly: the double of k·T/N, the instant the method switches at.
    const double k = std::round(s.start / p.duration * p.steps);
    if (s.start != p.duration * k / p.steps)
      throw InputError(f + ".start",
                       fmt::format("must lie on the grid of step {} s (a switch between grid "
                                   "instants is not modelled; the nearest is {}), got {}",
                                   p.duration / p.steps, p.duration * k / p.steps, s.start));
  }
  box(p.x0_lo, p.x0_hi, n, "initial", "initial state");
  box(p.w_lo, p.w_hi, m, "input", "input");
  if (p.outputs.empty() || p.outputs.size() > 64)
    throw InputError("bounds", fmt::format("needs 1 to 64 bounds, got {}", p.outputs.size()));
  std::set<std::string> names;
  for (std::size_t i = 0; i < p.outputs.size(); ++i) {
    const OutputBound& b = p.outputs[i];
    const std::string f = fmt::format("bounds[{}]", i);
    if (b.name.empty() || !names.insert(b.name).second)
      throw InputError(f + ".name", "must be given and differ from the other bounds' names");
    if (b.c.size() != n)
      throw InputError(f + ".c",
                       fmt::format("needs {} entries (the state), got {}", n, b.c.size()));
    finite_entries(b.c, f + ".c");
    radius_entries(b.c_radius, b.c, f + ".c_radius");
    if (std::isnan(b.lo) || std::isnan(b.hi) || !(b.lo <= b.hi) || b.lo == INFINITY ||
        b.hi == -INFINITY)
      throw InputError(f, fmt::format("needs lo <= hi, got [{}, {}]", b.lo, b.hi));
    if (!(b.start >= 0 && b.start <= p.duration && b.end >= b.start))
      throw InputError(f, fmt::format("needs 0 <= start <= duration and end >= start, got "
                                      "[{}, {}]",
                                      b.start, b.end));
  }
}

}  // namespace platoon::proofs
