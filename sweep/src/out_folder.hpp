#pragma once
// Internal to sweep: the append-only files of a sweep (results.jsonl, timing.jsonl) and a
// falsification (history.jsonl), and the checks of an output folder before a run writes there.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace platoon::sweep::detail {

namespace fs = std::filesystem;

// An append-only file written one whole line per write(2) (O_APPEND: a line is never
// interleaved with another, and a kill leaves at most the last one cut short).
class LineFile {
 public:
  explicit LineFile(const fs::path& p)
      : fd_(::open(p.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0)
      throw std::runtime_error("cannot open " + p.string() + ": " + std::strerror(errno));
  }
  ~LineFile() { ::close(fd_); }
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;
  void append(std::string line) {
    line += '\n';
    const std::lock_guard<std::mutex> lock(mutex_);
    const char* p = line.data();
    std::size_t left = line.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw std::runtime_error(std::string("write failed: ") + std::strerror(errno));
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }

 private:
  int fd_;
  std::mutex mutex_;
};

// A new run's folder: absent, or empty but for the lock file another run left (it stays:
// removing it would race). @throws core::InputError("--out") when it holds one of `markers`
// (a run of `what` already: --resume continues it) or anything else.
void check_fresh_folder(const fs::path& dir, const std::vector<fs::path>& markers,
                        const std::string& what);

}  // namespace platoon::sweep::detail
