#include "platoon/io/output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "platoon/core/error.hpp"

namespace platoon::io {

namespace fs = std::filesystem;

namespace {

std::string reason(const std::error_code& ec) {
  return ec.message();
}

// Removes DIR.partial-<pid> siblings whose process is gone (a run killed with -9).
void remove_stale_partials(const fs::path& final_dir) {
  std::error_code ec;
  const fs::path parent = final_dir.parent_path().empty() ? fs::path(".") : final_dir.parent_path();
  const std::string prefix = final_dir.filename().string() + ".partial-";
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string pid_text = n.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still alive
    std::error_code rm;
    fs::remove_all(it->path(), rm);
  }
}

}  // namespace

bool is_plain_file_name(const std::string& name) noexcept {
  return !name.empty() && name.size() <= 200 && name != "." && name != ".." &&
         name.find('/') == std::string::npos && name.find('\0') == std::string::npos;
}

fs::path normalised_out(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (!n.empty() && n.filename().empty()) n = n.parent_path();  // "x/" → "x"
  return n.empty() ? fs::path(".") : n;
}

OutputDir::OutputDir(fs::path final_dir, std::string marker, std::string option)
    : final_(normalised_out(final_dir)), option_(std::move(option)) {
  const std::string shown = fmt::format("'{}'", final_.string());
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    if (!fs::is_directory(final_, ec))
      throw core::InputError(option_, shown + " exists and is not a directory");
    const bool ours = fs::exists(final_ / marker, ec);
    const bool empty = fs::is_empty(final_, ec);
    if (!ours && !empty)
      throw core::InputError(option_, shown + " exists and is not a platoon output folder (no " +
                                          marker +
                                          "): it would be replaced whole; choose a new folder");
  }
  const fs::path parent = fs::absolute(final_).parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw core::InputError(option_, "cannot create '" + parent.string() + "': " + reason(ec));
  remove_stale_partials(final_);
  tmp_ = fs::path(final_.string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec) {
    // mkdir in /proc or /sys fails with ENOENT although the folder exists: say what it is.
    std::error_code dir_ec;
    const bool virtual_fs =
        ec == std::errc::no_such_file_or_directory && fs::is_directory(parent, dir_ec);
    throw core::InputError(
        option_, "cannot write in '" + parent.string() + "': " +
                     (virtual_fs ? std::string("it does not take new folders (a virtual file "
                                               "system such as /proc or /sys)")
                      : ec       ? reason(ec)
                                 : std::string("cannot create a folder there")));
  }
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

fs::path OutputDir::path(const std::string& name) const {
  if (!is_plain_file_name(name))
    throw std::logic_error("output file name '" + name + "' is not a plain file name");
  return tmp_ / name;
}

void OutputDir::write_file(const std::string& name, const std::string& content) const {
  std::ofstream out(path(name), std::ios::binary);
  out << content;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path(name).string());
}

void OutputDir::commit() {
  std::error_code ec;
  if (!fs::exists(final_, ec)) {
    fs::rename(tmp_, final_);
  } else {
    // One atomic exchange: DIR holds either all old or all new files, never a mix.
    if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0)
      throw std::runtime_error("cannot replace " + final_.string() + ": " + std::strerror(errno));
    fs::remove_all(tmp_, ec);  // now the old contents
  }
  committed_ = true;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file_atomic(const fs::path& file, const std::string& content,
                       const std::string& option) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(file, ec)))
    throw core::InputError(option.empty() ? file.string() : option,
                           "'" + file.string() + "' is a directory: name a file");
  // FILE.tmp-<pid>-<random>: exclusive and unpredictable, and still telling whose it was.
  std::string name = file.string() + ".tmp-" + std::to_string(::getpid()) + "-XXXXXX";
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int e = errno;
    ::close(fd);
    ::unlink(name.c_str());
    throw std::runtime_error(std::string(what) + " " + file.string() + ": " + std::strerror(e));
  };
  // mkostemp creates 0600; a file created by open would have 0666 less the umask. Read from
  // /proc (setting and restoring it would change it for the other threads meanwhile).
  static const mode_t mask = [] {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("Umask:", 0) == 0)
        return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    return static_cast<mode_t>(022);
  }();
  if (::fchmod(fd, 0666 & ~mask) != 0) fail("cannot write");
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write");
    done += static_cast<std::size_t>(n);
  }
  // On disk before the rename makes it visible: after a crash the file is the old or the new,
  // not a new name with missing content (a resume trusts what it finds).
  if (::fsync(fd) != 0) fail("cannot write");
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(name.c_str());
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(e));
  }
  if (::rename(name.c_str(), file.c_str()) != 0) {
    const int e = errno;
    ::unlink(name.c_str());
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(e));
  }
}

}  // namespace platoon::io
