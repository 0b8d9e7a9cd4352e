#pragma once
// The pieces certified_loop.cpp and the held-loop certifiers (event_zeno.cpp) assemble a
// scenario's linear loop from, in ball arithmetic (certified_loop.hpp says what the loop is;
// docs/certification.md why it is sound). Internal to proofs_numeric.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "arb_matrix.hpp"
#include "platoon/core/linear_form.hpp"
#include "platoon/core/output_bound.hpp"
#include "platoon/core/platoon.hpp"
#include "platoon/core/topology.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"

namespace platoon::proofs::loop {

// A decimal's double x stands for x ± |x|·2⁻⁵³ (integers exact): from_decimals' rule.
arb::Ball decimal(double x);
// A plant's entry (linear_form.hpp: within 2⁻⁵¹ relative of its real value).
arb::Ball plant_entry(double x);

// A linear form over the states and, in the last column, the input r̈.
using Row = std::vector<arb::Ball>;
void add(Row& row, std::size_t col, const arb::Ball& coef);
void add_scaled(Row& row, const Row& other, const arb::Ball& coef);
arb::Ball negated(const arb::Ball& b);

// The hull of r̈ over the reference's segments (0 included: the final hold), each end widened
// outwards; "" or why not.
std::string acceleration_box(const core::ReferenceAxisSpec& ref, double& lo, double& hi);

// The loop's layout: states r, ṙ, then each vehicle's plant entries, then ξ_i in the rate form.
struct Layout {
  std::vector<std::size_t> first;  // per vehicle index, its plant's first state
  std::vector<core::LinearLaw> laws;
  std::vector<core::LinearPlantAxis> plants;
  std::size_t states = 2;
  std::size_t xi(std::size_t i) const {
    return first[i] + static_cast<std::size_t>(plants[i].A.rows());
  }
  std::size_t p(std::size_t i) const { return first[i] + core::slot::p; }
  std::size_t v(std::size_t i) const { return first[i] + core::slot::v; }
};

// "" or why the vehicles' laws and plants are not linear (the trigger policy is the caller's).
std::string layout_of(const core::Scenario& s, const core::PlatoonModel& pm, Layout& out);

// The modes: one per set of links down, from the fault windows; "" or why not.
std::string schedule_of(const core::Scenario& s, const core::Topology& topology,
                        const Layout& layout, std::vector<std::set<std::pair<int, int>>>& modes,
                        std::vector<ModeSwitch>& schedule);

// The fewest steps N >= duration/step (up to 4 times as many) with every switch on the grid
// exactly (linear_reach's rule); 0 when there is none.
int grid_steps(double duration, double step, const std::vector<ModeSwitch>& schedule);

// Mode `down`'s A and B as balls: the layout's states, the law with those links taken out; B's
// column 0 is r̈, and with hold_inputs column 1 + i is vehicle i's hold error e_i (its plant
// applies u_i = L_i + e_i). u_rows: each u_i over the states and r̈. why: "" or why not.
void assemble(const core::PlatoonModel& pm, const Layout& L,
              const std::set<std::pair<int, int>>& down, arb::Matrix& A, arb::Matrix& B,
              std::vector<Row>& u_rows, std::string& why, bool hold_inputs = false);

// The change of coordinates the enclosure is computed in: x = T z with z the vehicles' p̃_i − r
// and v_i − ṙ (sign 1; −1 gives T⁻¹).
arb::Matrix to_relative(const Layout& L, int sign);

// A ball matrix as doubles and radii that enclose it.
void split(const arb::Matrix& m, Eigen::MatrixXd& mid, Eigen::MatrixXd& rad);

// Output y's direction c over the states and its constant (offsets δ), or why not.
std::string output_of(const core::OutputBound& b, const core::PlatoonModel& pm, const Layout& L,
                      const std::vector<Row>& u_rows, Row& c, arb::Ball& offset);

// x(0): r = p0, ṙ = v0, each vehicle's initial state with p̃ = p − δ, as balls.
arb::Matrix initial_state(const core::Scenario& s, const core::PlatoonModel& pm, const Layout& L);

}  // namespace platoon::proofs::loop
