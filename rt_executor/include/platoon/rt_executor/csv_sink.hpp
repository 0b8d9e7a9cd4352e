#pragma once
// CSV writer sink: trajectories (one row per vehicle per record instant) and events (one row
// per trigger). Writes to ostreams only: where the bytes go (a temporary file renamed at the
// end) is io's business. Numbers are printed with a fixed format, so equal runs give
// byte-identical files.
#include <ostream>

#include "platoon/rt_executor/sink.hpp"

namespace platoon::rt {

class CsvSink final : public Sink {
 public:
  // Either stream may be null.
  CsvSink(std::ostream* trajectories, std::ostream* events)
      : traj_(trajectories), events_(events) {}
  bool wants_records() const override { return traj_ != nullptr; }
  void on_start(const RunView& v) override;
  void on_record(const RunView& v) override;
  void on_trigger(const TriggerRecord& r, const RunView& v) override;

 private:
  std::ostream* traj_;
  std::ostream* events_;
};

}  // namespace platoon::rt
