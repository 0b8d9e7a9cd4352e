#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <utility>

namespace platoon::sweep::detail {

Progress::Progress(std::uint64_t total, std::uint64_t done_before, bool enabled,
                   std::string command, std::string unit)
    : total_(total),
      done_(done_before),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) == 1),
      command_(std::move(command)),
      unit_(std::move(unit)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::case_done(const std::map<std::string, int>& failed_claims) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  ++session_done_;
  for (const auto& [c, n] : failed_claims) failures_[c] += n;
  const auto now = std::chrono::steady_clock::now();
  if (!enabled_) return;
  if (tty_ ? now - last_ >= std::chrono::milliseconds(100)
           : now - last_ >= std::chrono::seconds(10)) {
    last_ = now;
    draw(false);
  }
}

void Progress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_) draw(true);
}

void Progress::draw(bool final) {
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = secs > 0 ? static_cast<double>(session_done_) / secs : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  std::string fails;
  for (const auto& [c, n] : failures_) fails += fmt::format(" {} {}", c, n);
  if (fails.empty()) fails = " none";
  const std::string text = fmt::format("{}/{} {}, {:.1f}/s, ETA {:.0f} s, failed:{}", done_, total_,
                                       unit_, rate, eta, fails);
  if (tty_) {
    constexpr int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %s\033[K%s",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), text.c_str(),
                 final ? "\n" : "");
  } else {
    std::fprintf(stderr, "[platoon] %s: %s\n", command_.c_str(), text.c_str());
  }
  std::fflush(stderr);
}

}  // namespace platoon::sweep::detail
