#include "platoon/io/output.hpp"

#include <unistd.h>

#include <stdexcept>

#include "platoon/core/error.hpp"

namespace platoon::io {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.empty()) final_ = ".";
  if (fs::exists(final_) && !fs::is_directory(final_))
    throw core::InputError("--out", "'" + final_.string() + "' exists and is not a directory");
  fs::path parent = fs::absolute(final_).parent_path();
  if (!fs::exists(parent))
    fs::create_directories(parent);  // only parents; DIR itself comes at commit
  tmp_ = fs::path(final_.string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(tmp_);
  fs::create_directories(tmp_);
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void OutputDir::write_file(const std::string& name, const std::string& content) const {
  std::ofstream out(path(name), std::ios::binary);
  out << content;
  if (!out) throw std::runtime_error("cannot write " + path(name).string());
}

void OutputDir::commit() {
  if (!fs::exists(final_)) {
    fs::rename(tmp_, final_);
  } else {
    if (!fs::is_directory(final_))
      throw std::runtime_error(final_.string() + " exists and is not a directory");
    for (const auto& e : fs::directory_iterator(tmp_))
      fs::rename(e.path(), final_ / e.path().filename());
    fs::remove_all(tmp_);
  }
  committed_ = true;
}

void write_file_atomic(const fs::path& file, const std::string& content) {
  const fs::path tmp = fs::path(file.string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + file.string());
    }
  }
  fs::rename(tmp, file);
}

}  // namespace platoon::io
