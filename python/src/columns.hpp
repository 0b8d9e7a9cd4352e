#pragma once
// A sink keeping a run's three tables — trajectories.csv, events.csv and formation.csv, their
// numbers from rt_executor/rows.hpp, the code the CSV files are printed from — as row-major
// tables handed to NumPy without a copy: one structured array per table (its memory a
// huge-page buffer, few page faults), and each column a view into it.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include "platoon/rt_executor/huge_page_allocator.hpp"
#include "platoon/rt_executor/rows.hpp"
#include "platoon/rt_executor/sink.hpp"

namespace platoon::python {

// Rows of 8-byte slots, each a double or an int32 (in the slot's first 4 bytes).
class RowTable {
 public:
  void define(std::vector<std::string> names, std::vector<bool> is_int, std::size_t rows_hint);
  // Starts a row; then set(slot, value) for every slot.
  void add_row() { data_.resize(data_.size() + names_.size()); }
  void set(std::size_t slot, double v) { data_[data_.size() - names_.size() + slot] = v; }
  void set_int(std::size_t slot, std::int32_t v);
  // {column: 1-D view} in the CSV's column order, and the structured array itself under
  // `table_key`. The arrays take over the rows' memory (the table is empty afterwards).
  pybind11::dict take(const char* table_key);

 private:
  std::vector<std::string> names_;
  std::vector<bool> is_int_;
  rt::HugePageVector<double> data_;
};

class ColumnSink final : public rt::Sink {
 public:
  bool wants_records() const override { return true; }
  void on_start(const rt::RunView& v) override;
  void on_record(const rt::RunView& v) override;
  void on_trigger(const rt::TriggerRecord& r, const rt::RunView& v) override;

  // {"trajectories": {column: array}, "events": {...}, "formation": {...}}.
  pybind11::dict take();

 private:
  RowTable traj_, events_, form_;
  std::vector<double> row_;
};

}  // namespace platoon::python
