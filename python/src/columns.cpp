#include "columns.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace platoon::python {

namespace py = pybind11;

void RowTable::define(std::vector<std::string> names, std::vector<bool> is_int,
                      std::size_t rows_hint) {
  names_ = std::move(names);
  is_int_ = std::move(is_int);
  // Reserved, not touched: address space only (pages are faulted in as rows arrive), so a
  // generous hint costs nothing and spares the copies of growing.
  data_.clear();
  data_.reserve(rows_hint * names_.size());
}

void RowTable::set_int(std::size_t slot, std::int32_t v) {
  double cell = 0;
  std::memcpy(&cell, &v, sizeof v);
  set(slot, cell);
}

py::dict RowTable::take(const char* table_key) {
  const std::size_t width = names_.size(), rows = width ? data_.size() / width : 0;
  py::list names, formats, offsets;
  for (std::size_t c = 0; c < width; ++c) {
    names.append(names_[c]);
    formats.append(is_int_[c] ? "<i4" : "<f8");
    offsets.append(8 * c);
  }
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  spec["offsets"] = offsets;
  spec["itemsize"] = 8 * width;
  const py::dtype dtype = py::dtype::from_args(spec);
  auto* owned = new rt::HugePageVector<double>(std::move(data_));
  const py::capsule free(owned,
                         [](void* p) { delete static_cast<rt::HugePageVector<double>*>(p); });
  const py::array table(dtype, {static_cast<py::ssize_t>(rows)}, {}, owned->data(), free);
  py::dict d;
  for (std::size_t c = 0; c < width; ++c) d[py::str(names_[c])] = table[py::str(names_[c])];
  d[table_key] = table;
  names_.clear();
  return d;
}

void ColumnSink::on_start(const rt::RunView& v) {
  const std::size_t n = v.vehicles.size();
  const auto instants =
      static_cast<std::size_t>(v.scenario.duration / v.scenario.metrics.record_interval) + 2;
  const auto samples = static_cast<std::size_t>(v.scenario.duration / v.scenario.measurement.T) + 2;

  std::vector<std::string> t = {"t", "vehicle"};
  for (const char* f : rt::kTrajectoryFields) t.emplace_back(f);
  std::vector<bool> t_int(t.size(), false);
  t_int[1] = true;
  traj_.define(t, t_int, instants * n);

  events_.define({"t", "vehicle", "interval", "term", "next_interval", "next_term", "u_x", "u_y",
                  "abs_u", "udot_x", "udot_y", "abs_udot"},
                 {false, true, false, true, false, true, false, false, false, false, false, false},
                 n * samples);  // a bound of one trigger per vehicle per sample, reserved only

  const std::vector<std::string> f = rt::formation_columns(n);
  form_.define(f, std::vector<bool>(f.size(), false), instants);
}

void ColumnSink::on_record(const rt::RunView& v) {
  double row[rt::kTrajectoryFields.size()];
  for (std::size_t i = 0; i < v.vehicles.size(); ++i) {
    rt::trajectory_row(v, i, row);
    traj_.add_row();
    traj_.set(0, v.t);
    traj_.set_int(1, static_cast<std::int32_t>(i + 1));
    for (std::size_t c = 0; c < rt::kTrajectoryFields.size(); ++c) traj_.set(c + 2, row[c]);
  }
  row_.clear();
  rt::formation_row(v, row_);
  form_.add_row();
  form_.set(0, v.t);
  for (std::size_t c = 0; c < row_.size(); ++c) form_.set(c + 1, row_[c]);
}

void ColumnSink::on_trigger(const rt::TriggerRecord& r, const rt::RunView&) {
  events_.add_row();
  events_.set(0, r.t);
  events_.set_int(1, r.vehicle);
  events_.set(2, r.since_last);
  events_.set_int(3, static_cast<std::int32_t>(r.ended_by));
  events_.set(4, r.next_interval);
  events_.set_int(5, static_cast<std::int32_t>(r.next_term));
  events_.set(6, r.u[0]);
  events_.set(7, r.u[1]);
  events_.set(8, std::hypot(r.u[0], r.u[1]));
  events_.set(9, r.u_dot[0]);
  events_.set(10, r.u_dot[1]);
  events_.set(11, std::isnan(r.u_dot[0]) ? NAN : std::hypot(r.u_dot[0], r.u_dot[1]));
}

py::dict ColumnSink::take() {
  py::dict d;
  d["trajectories"] = traj_.take("_table");
  d["events"] = events_.take("_table");
  d["formation"] = form_.take("_table");
  return d;
}

}  // namespace platoon::python
