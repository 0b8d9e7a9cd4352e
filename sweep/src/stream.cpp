#include "platoon/sweep/stream.hpp"

#include <algorithm>

#include "execution.hpp"
#include "platoon/sweep/runner.hpp"

namespace platoon::sweep {

CaseStream::CaseStream(SweepSpec spec, int jobs)
    : spec_(std::move(spec)), window_(4 * static_cast<std::size_t>(clamp_jobs(jobs))) {
  for (int j = 0; j < clamp_jobs(jobs); ++j) pool_.emplace_back([this] { work(); });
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
    Finished f;
    try {
      f.outcome = detail::outcome_of(spec_, k);
    } catch (...) {
      f.error = std::current_exception();
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_.emplace(k, std::move(f));
    }
    ready_.notify_all();
  }
}

CaseStream::Status CaseStream::next(Outcome& out, std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (emitted_ >= spec_.cases) return Status::finished;
  if (!ready_.wait_for(lock, wait, [&] { return done_.count(emitted_) > 0; }))
    return Status::waiting;
  Finished f = std::move(done_.extract(emitted_).mapped());
  ++emitted_;
  room_.notify_all();
  if (f.error) std::rethrow_exception(f.error);
  out = std::move(f.outcome);
  return Status::ready;
}

}  // namespace platoon::sweep
