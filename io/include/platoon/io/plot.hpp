#pragma once
// Figures with gnuplot (PNG and SVG): the paper's Figure 2 (a) longitudinal tracking,
// (b) lateral tracking, (c) safe distances, and Figure 3 (inter-event intervals, log scale).
// Data: DIR/formation.csv (wide, written by FormationCsvSink) and DIR/events.csv.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "platoon/rt_executor/sink.hpp"

namespace platoon::io {

// Wide CSV at record instants: t, r_x, r_y, then per vehicle p_x, p_y, longitudinal error,
// lateral error, distance to the previous vehicle (Euclidean; 0 column for AV1).
class FormationCsvSink final : public rt::Sink {
 public:
  explicit FormationCsvSink(std::ostream& out) : out_(out) {}
  bool wants_records() const override { return true; }
  void on_start(const rt::RunView& v) override;
  void on_record(const rt::RunView& v) override;

 private:
  std::ostream& out_;
  std::vector<double> row_;  // reused: no allocation per record
};

bool gnuplot_available();

// Runs `gnuplot SCRIPT` in DIR (a file there), its output into DIR/LOG: true when gnuplot
// succeeded. DIR reaches the shell as one quoted word, whatever it holds.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script,
                 const std::string& log);

// Writes DIR/plots.gp and runs gnuplot on it in DIR. Returns the written image names; throws
// std::runtime_error when gnuplot fails. `title` names the scenario and policy.
std::vector<std::string> write_plots(const std::filesystem::path& dir, const std::string& title,
                                     int vehicles, double min_distance);

}  // namespace platoon::io
