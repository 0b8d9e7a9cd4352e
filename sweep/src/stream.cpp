#include "platoon/sweep/stream.hpp"

#include <algorithm>

#include "execution.hpp"

namespace platoon::sweep {

CaseStream::CaseStream(SweepSpec spec, int jobs)
    : spec_(std::move(spec)), window_(4 * static_cast<std::size_t>(std::clamp(jobs, 1, 256))) {
  for (int j = 0; j < std::clamp(jobs, 1, 256); ++j) pool_.emplace_back([this] { work(); });
}

CaseStream::~CaseStream() {
  stop();
  for (auto& t : pool_) t.join();
}

void CaseStream::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  room_.notify_all();
  ready_.notify_all();
}

void CaseStream::work() {
  for (;;) {
    std::uint64_t k;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // Run ahead of the consumer by at most window_ cases: memory stays bounded.
      room_.wait(lock, [&] { return stop_ || started_ < emitted_ + window_; });
      if (stop_ || started_ >= spec_.cases) return;
      k = started_++;
    }
    std::optional<Outcome> oc;
    std::exception_ptr error;
    try {
      oc = detail::outcome_of(spec_, k);
    } catch (...) {
      error = std::current_exception();
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_.emplace(k, std::move(oc));
      if (error) errors_.emplace(k, error);
    }
    ready_.notify_all();
  }
}

CaseStream::Status CaseStream::next(Outcome& out, std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (emitted_ >= spec_.cases) return Status::finished;
  if (!ready_.wait_for(lock, wait, [&] { return done_.count(emitted_) > 0; }))
    return Status::waiting;
  auto node = done_.extract(emitted_);
  const auto error = errors_.find(emitted_);
  ++emitted_;
  room_.notify_all();
  if (error != errors_.end()) {
    const std::exception_ptr e = error->second;
    errors_.erase(error);
    std::rethrow_exception(e);
  }
  out = std::move(*node.mapped());
  return Status::ready;
}

}  // namespace platoon::sweep
