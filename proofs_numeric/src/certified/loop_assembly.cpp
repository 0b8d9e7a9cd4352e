// The assembly of a scenario's linear loop in ball arithmetic (loop_assembly.hpp).
#include "loop_assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "platoon/core/fault_model.hpp"

namespace platoon::proofs::loop {

using arb::Ball;
using arb::kPrec;
using core::Edge;
using core::OutputSignal;

// A decimal's double x stands for x ± |x|·2⁻⁵³ (integers exact): from_decimals' rule.
Ball decimal(double x) {
  Eigen::MatrixXd m(1, 1);
  m(0, 0) = x;
  const arb::Matrix b = arb::from_decimals(m);
  Ball out;
  arb_set(out.get(), b.at(0, 0));
  return out;
}

// A plant's entry (linear_form.hpp: within 2⁻⁵¹ relative of its real value).
Ball plant_entry(double x) {
  Ball out(x);
  if (x != 0.0) mag_set_d(arb_radref(out.get()), std::ldexp(std::fabs(x), -51));
  return out;
}

void add(Row& row, std::size_t col, const Ball& coef) {
  arb_add(row[col].get(), row[col].get(), coef.get(), kPrec);
}
void add_scaled(Row& row, const Row& other, const Ball& coef) {
  for (std::size_t k = 0; k < row.size(); ++k)
    arb_addmul(row[k].get(), other[k].get(), coef.get(), kPrec);
}
Ball negated(const Ball& b) {
  Ball out;
  arb_neg(out.get(), b.get());
  return out;
}

// The hull of r̈ over the reference's segments (0 included: the final hold), each end widened
// outwards; "" or why not.
std::string acceleration_box(const core::ReferenceAxisSpec& ref, double& lo, double& hi) {
  using Kind = core::SpeedSegment::Kind;
  Ball v = decimal(ref.v0), a_lo(0.0), a_hi(0.0);
  const auto include = [&](const Ball& a) {
    arb_min(a_lo.get(), a_lo.get(), a.get(), kPrec);
    arb_max(a_hi.get(), a_hi.get(), a.get(), kPrec);
  };
  for (const core::SpeedSegment& seg : ref.segments) {
    const Ball D = decimal(seg.duration);
    if (seg.kind == Kind::hold) continue;
    if (seg.kind == Kind::sine) {  // r̈ = A ω cos ωτ ∈ [−|A|ω, |A|ω]; v += A sin ωD
      Ball amp = decimal(seg.amplitude), w = decimal(seg.omega), peak, sn, t;
      arb_abs(peak.get(), amp.get());
      arb_mul(peak.get(), peak.get(), w.get(), kPrec);
      include(peak);
      include(negated(peak));
      arb_mul(t.get(), w.get(), D.get(), kPrec);
      arb_sin(sn.get(), t.get(), kPrec);
      arb_addmul(v.get(), amp.get(), sn.get(), kPrec);
      continue;
    }
    // ramp: r̈ = Δv/D; quintic: Δv/D · 30 s²(1 − s)², between 0 and 1.875 Δv/D.
    Ball v_end = decimal(seg.v_end), a;
    arb_sub(a.get(), v_end.get(), v.get(), kPrec);
    arb_div(a.get(), a.get(), D.get(), kPrec);
    if (seg.kind == Kind::quintic) {  // 1.875 = 15/8, exact
      arb_mul_ui(a.get(), a.get(), 15, kPrec);
      arb_mul_2exp_si(a.get(), a.get(), -3);
    }
    include(a);
    v = v_end;
  }
  lo = arb::lower(a_lo.get());
  hi = arb::upper(a_hi.get());
  if (!std::isfinite(lo) || !std::isfinite(hi))
    return "reference.x: its acceleration has no finite bound";
  return "";
}

// "" or why the loop is not the switched linear system certify_loop assembles.
std::string layout_of(const core::Scenario& s, const core::PlatoonModel& pm, Layout& out) {
  for (std::size_t i = 0; i < pm.vehicles.size(); ++i) {
    const core::VehicleModel& m = pm.vehicles[i];
    std::optional<core::LinearLaw> law = core::family_of(m).linear_law(m);
    if (!law)
      return fmt::format("controller.family {}: its law is not linear (nonlinear family)",
                         s.controller.family);
    core::LinearPlantAxis plant;
    if (std::string why = core::plant_of(m).linear_x_axis(m.plant, plant); !why.empty()) return why;
    for (Eigen::Index k = 0; k < plant.A.rows(); ++k)
      if (plant.A(k, core::slot::p) != 0.0)
        return fmt::format(
            "plant.kind {}: a plant that reads its own position (row {}) is not "
            "certified (the loop's positions are relative to the formation)",
            s.plant.kind, k);
    out.first.push_back(out.states);
    out.states += static_cast<std::size_t>(plant.A.rows()) + (law->rate ? 1 : 0);
    out.laws.push_back(std::move(*law));
    out.plants.push_back(std::move(plant));
  }
  return "";
}

// The modes: one per set of links down, from the fault windows; "" or why not.
std::string schedule_of(const core::Scenario& s, const core::Topology& topology,
                        const Layout& layout, std::vector<std::set<std::pair<int, int>>>& modes,
                        std::vector<ModeSwitch>& schedule) {
  struct Window {
    double start, end;
    std::vector<Edge> links;
  };
  std::vector<Window> windows;
  for (const core::FaultModel* f : core::fault_models().all()) {
    const std::vector<core::FaultEntry>& entries = s.faults.list(f->name());
    for (std::size_t k = 0; k < entries.size(); ++k) {
      std::optional<std::vector<Edge>> down = f->links_taken_down(entries[k], topology);
      if (!down)
        return fmt::format(
            "faults.{}[{}]: it does more than take links down (not a linear "
            "mode switch)",
            f->name(), k);
      windows.push_back({entries[k].start, entries[k].end, std::move(*down)});
    }
  }
  for (const core::LinearLaw& law : layout.laws)
    if (law.link_hold > 0.0 && !windows.empty())
      return fmt::format(
          "{}: {} s: a link taken down still counts for that long (its last packet "
          "predicted), not a linear mode switch; 0 drops it at once",
          law.link_hold_key, law.link_hold);
  // The run switches a link at the first sample instant at or after a window's edge (the
  // executor integrates between samples): an edge between them is not the loop certified.
  const auto ticks = [](double t) { return std::llround(t * 1e9); };  // ns, as the executor's
  for (const Window& w : windows)
    for (const double t : {w.start, w.end})
      if (t > 0.0 && t < s.duration && ticks(t) % ticks(s.measurement.T) != 0)
        return fmt::format(
            "a link fault's window edge at {:g} s lies between sample instants "
            "(measurement.T = {:g} s), where the run switches later",
            t, s.measurement.T);
  std::set<double> cuts = {0.0};
  for (const Window& w : windows) {
    if (w.start > 0.0 && w.start < s.duration) cuts.insert(w.start);
    if (w.end > 0.0 && w.end < s.duration) cuts.insert(w.end);
  }
  std::map<std::set<std::pair<int, int>>, int> index;
  for (double t : cuts) {
    std::set<std::pair<int, int>> down;
    for (const Window& w : windows)
      if (t >= w.start && t < w.end)
        for (const Edge& e : w.links) down.insert({e.from, e.to});
    auto [it, fresh] = index.try_emplace(down, static_cast<int>(modes.size()));
    if (fresh) modes.push_back(down);
    if (schedule.empty() || schedule.back().mode != it->second) schedule.push_back({t, it->second});
  }
  return "";
}

namespace {
// linear_reach's limit on the grid (validate.cpp).
constexpr double kMaxSteps = 200000;
}  // namespace

// The fewest steps N >= duration/step (up to 4 times as many) with every switch on the grid
// exactly (linear_reach's rule); 0 when there is none.
int grid_steps(double duration, double step, const std::vector<ModeSwitch>& schedule) {
  const double n0 = std::ceil(duration / step);
  if (!(n0 >= 1.0 && n0 <= kMaxSteps)) return 0;
  const int last = static_cast<int>(std::min(4.0 * n0, kMaxSteps));
  for (int n = static_cast<int>(n0); n <= last; ++n) {
    bool on = true;
    for (const ModeSwitch& sw : schedule) {
      const double k = std::round(sw.start / duration * n);
      on = on && sw.start == duration * k / n;
    }
    if (on) return n;
  }
  return 0;
}

// Mode `down`'s A and B as balls: the header's layout, the law with those links taken out.
void assemble(const core::PlatoonModel& pm, const Layout& L,
              const std::set<std::pair<int, int>>& down, arb::Matrix& A, arb::Matrix& B,
              std::vector<Row>& u_rows, std::string& why, bool hold_inputs) {
  const std::size_t S = L.states, n = pm.vehicles.size();
  const Row zero(S + 1);
  arb_one(A.at(0, 1));  // ṙ
  arb_one(B.at(1, 0));  // r̈
  // L_i without the terms on inputs, which only rate rows may have (continuous_mismatch).
  std::vector<Row> law(n, zero);
  std::vector<std::vector<std::pair<std::size_t, Ball>>> input_terms(n);  // (j, gain on u_j)
  for (std::size_t i = 0; i < n; ++i) {
    const core::LinearLaw& g = L.laws[i];
    Row& l = law[i];
    add(l, 0, decimal(g.reference[0]));
    add(l, 1, decimal(g.reference[1]));
    add(l, S, decimal(g.reference[2]));
    add(l, L.p(i), decimal(g.own[0]));
    add(l, L.v(i), decimal(g.own[1]));
    const int acc = core::plant_of(pm.vehicles[i]).acceleration_slot();
    if (acc >= 0)
      add(l, L.first[i] + static_cast<std::size_t>(acc), decimal(g.own[2]));
    else if (g.own[2] != 0.0)
      input_terms[i].push_back({i, decimal(g.own[2])});
    if (i > 0) {  // p̃_{i−1} − p̃_i = p_{i−1} − p_i − d_r exactly
      const Ball g0 = decimal(g.gap[0]), g1 = decimal(g.gap[1]);
      add(l, L.p(i - 1), g0);
      add(l, L.p(i), negated(g0));
      add(l, L.v(i - 1), g1);
      add(l, L.v(i), negated(g1));
    }
    if (g.rate) add(l, L.xi(i), decimal(g.xi));
    for (const core::LinearLink& link : g.links) {
      if (down.count({link.source, pm.vehicles[i].id})) continue;
      const std::size_t j = static_cast<std::size_t>(link.source - 1);
      const Ball g0 = decimal(link.gains[0]), g1 = decimal(link.gains[1]);
      add(l, L.p(j), g0);
      add(l, L.p(i), negated(g0));
      add(l, L.v(j), g1);
      add(l, L.v(i), negated(g1));
      if (link.gains[2] != 0.0) input_terms[i].push_back({j, decimal(link.gains[2])});
    }
  }
  // u_i: ξ_i, or the static L_i (which reads no input).
  u_rows.assign(n, zero);
  for (std::size_t i = 0; i < n; ++i) {
    if (L.laws[i].rate) {
      arb_one(u_rows[i][L.xi(i)].get());
    } else if (!input_terms[i].empty()) {
      why = fmt::format("AV{}'s static law reads an applied input (an algebraic loop)", i + 1);
      return;
    } else {
      u_rows[i] = law[i];
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& [j, gain] : input_terms[i]) add_scaled(law[i], u_rows[j], gain);
  // The rows: each plant entry, A_p x + b_p u_i; ξ̇_i = L_i.
  const auto set_row = [&](std::size_t r, const Row& row) {
    for (std::size_t c = 0; c < S; ++c)
      arb_add(A.at(static_cast<slong>(r), static_cast<slong>(c)),
              A.at(static_cast<slong>(r), static_cast<slong>(c)), row[c].get(), kPrec);
    arb_add(B.at(static_cast<slong>(r), 0), B.at(static_cast<slong>(r), 0), row[S].get(), kPrec);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const core::LinearPlantAxis& pl = L.plants[i];
    for (Eigen::Index k = 0; k < pl.A.rows(); ++k) {
      Row row = zero;
      for (Eigen::Index c = 0; c < pl.A.cols(); ++c)
        if (pl.A(k, c) != 0.0)
          add(row, L.first[i] + static_cast<std::size_t>(c), plant_entry(pl.A(k, c)));
      if (pl.b(k) != 0.0) add_scaled(row, u_rows[i], plant_entry(pl.b(k)));
      set_row(L.first[i] + static_cast<std::size_t>(k), row);
      if (hold_inputs && pl.b(k) != 0.0) {  // e_i enters where u_i does
        const Ball b = plant_entry(pl.b(k));
        arb_add(B.at(static_cast<slong>(L.first[i] + static_cast<std::size_t>(k)),
                     static_cast<slong>(1 + i)),
                B.at(static_cast<slong>(L.first[i] + static_cast<std::size_t>(k)),
                     static_cast<slong>(1 + i)),
                b.get(), kPrec);
      }
    }
    if (L.laws[i].rate) set_row(L.xi(i), law[i]);
  }
}

// The change of coordinates the enclosure is computed in: x = T z with z the vehicles' p̃_i − r
// and v_i − ṙ (r and ṙ, the other entries as they are). A platoon near its formation then has
// small states even at 30 m/s, and the method's entrywise (absolute) terms stay small; T and T⁻¹
// are integer matrices, exact.
arb::Matrix to_relative(const Layout& L, int sign) {
  const slong S = static_cast<slong>(L.states);
  arb::Matrix T(S, S);
  arb_mat_one(T.get());
  for (std::size_t i = 0; i < L.first.size(); ++i) {
    arb_set_si(T.at(static_cast<slong>(L.p(i)), 0), sign);
    arb_set_si(T.at(static_cast<slong>(L.v(i)), 1), sign);
  }
  return T;
}

// A ball matrix as doubles and radii that enclose it.
void split(const arb::Matrix& m, Eigen::MatrixXd& mid, Eigen::MatrixXd& rad) {
  mid.resize(m.rows(), m.cols());
  rad.resize(m.rows(), m.cols());
  for (slong i = 0; i < m.rows(); ++i)
    for (slong j = 0; j < m.cols(); ++j) arb::mid_rad(m.at(i, j), mid(i, j), rad(i, j));
}

// Output y's direction c over the states and its constant (offsets δ), or why not.
std::string output_of(const core::OutputBound& b, const core::PlatoonModel& pm, const Layout& L,
                      const std::vector<Row>& u_rows, Row& c, Ball& offset) {
  const std::size_t S = L.states;
  c.assign(S + 1, Ball());
  const Ball h = decimal(pm.headway);
  for (const core::OutputTerm& t : b.terms) {
    const std::size_t i = static_cast<std::size_t>(t.vehicle - 1);
    const Ball g = decimal(t.gain);
    Row term(S + 1);
    Ball off;
    const auto delta = [&](std::size_t k) { return decimal(pm.vehicles[k].delta[0]); };
    switch (t.signal) {
      case OutputSignal::spacing_error:
        if (i == 0) {  // p_1 − (r + δ_1) = p̃_1 − r
          add(term, L.p(0), Ball(1.0));
          add(term, 0, Ball(-1.0));
        } else {
          add(term, L.p(i - 1), Ball(1.0));
          add(term, L.p(i), Ball(-1.0));
          add(term, L.v(i), negated(h));
        }
        break;
      case OutputSignal::gap:
        if (i == 0) {  // r − p_1 = r − p̃_1 − δ_1
          add(term, 0, Ball(1.0));
          add(term, L.p(0), Ball(-1.0));
          off = negated(delta(0));
        } else {
          add(term, L.p(i - 1), Ball(1.0));
          add(term, L.p(i), Ball(-1.0));
          arb_sub(off.get(), delta(i - 1).get(), delta(i).get(), kPrec);
        }
        break;
      case OutputSignal::relative_speed:
        add(term, i == 0 ? 1 : L.v(i - 1), Ball(1.0));
        add(term, L.v(i), Ball(-1.0));
        break;
      case OutputSignal::p_x:
        add(term, L.p(i), Ball(1.0));
        off = delta(i);
        break;
      case OutputSignal::v_x:
        add(term, L.v(i), Ball(1.0));
        break;
      case OutputSignal::u_x:
        if (!L.laws[i].rate)
          return fmt::format(
              "{}: u_x of AV{}, a static law's input, is no state of the loop "
              "(certified for the rate form only)",
              b.name, t.vehicle);
        term = u_rows[i];
        break;
      default:
        return fmt::format("{}: {} is on the lateral axis (the certifier covers x)", b.name,
                           core::to_string(t.signal));
    }
    add_scaled(c, term, g);
    arb_addmul(offset.get(), off.get(), g.get(), kPrec);
  }
  return "";
}

arb::Matrix initial_state(const core::Scenario& s, const core::PlatoonModel& pm, const Layout& L) {
  arb::Matrix x0(static_cast<slong>(L.states), 1);
  const auto set_x0 = [&](std::size_t k, const Ball& b) {
    arb_set(x0.at(static_cast<slong>(k), 0), b.get());
  };
  set_x0(0, decimal(s.reference_x.p0));
  set_x0(1, decimal(s.reference_x.v0));
  for (std::size_t i = 0; i < pm.vehicles.size(); ++i) {
    const core::HeldInputs held = core::initial_held(pm, s, static_cast<int>(i));
    const core::StateVector x = core::initial_state(pm, s, static_cast<int>(i), held);
    const std::size_t np = static_cast<std::size_t>(L.plants[i].A.rows());
    for (std::size_t k = 0; k < np + (L.laws[i].rate ? 1 : 0); ++k) {
      Ball b = decimal(x[k]);
      if (k == core::slot::p)
        arb_sub(b.get(), b.get(), decimal(pm.vehicles[i].delta[0]).get(), kPrec);
      set_x0(L.first[i] + k, b);
    }
  }
  return x0;
}

}  // namespace platoon::proofs::loop
