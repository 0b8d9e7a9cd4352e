#pragma once
// Internal to sweep: the progress display on stderr. On a terminal a bar redrawn in place (cases
// done/total, rate, ETA, failures so far per claim); otherwise (CI, pipes) a plain line every
// 10 s and at the end. Small on purpose: Debian has no C++ progress-bar library.
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace platoon::sweep::detail {

class Progress {
 public:
  // `command` and `unit` name what is counted in the plain lines ("sweep", "cases").
  Progress(std::uint64_t total, std::uint64_t done_before, bool enabled,
           std::string command = "sweep", std::string unit = "cases");
  // One more case done; `failed_claims` lists the claims it failed.
  void case_done(const std::map<std::string, int>& failed_claims);
  void finish();

 private:
  void draw(bool final);
  std::uint64_t total_, done_, session_done_ = 0;
  bool enabled_, tty_;
  std::string command_, unit_;
  std::map<std::string, int> failures_;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace platoon::sweep::detail
