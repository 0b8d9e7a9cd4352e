#pragma once
// Outputs that are never half-written: everything goes into a temporary sibling directory
// (DIR.partial-<pid>) and is renamed into place by commit(). If the run fails or is
// interrupted before commit(), the destructor removes the temporary directory, so no output
// directory or file that looks whole is left behind.
#include <filesystem>
#include <fstream>
#include <string>

namespace platoon::io {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path final_dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Where to write `name` now (inside the temporary directory).
  std::filesystem::path path(const std::string& name) const { return tmp_ / name; }
  void write_file(const std::string& name, const std::string& content) const;
  // Renames into place. If DIR already exists, each file is renamed into it (one atomic
  // rename per file); otherwise the whole directory is renamed at once.
  void commit();
  const std::filesystem::path& final_dir() const noexcept { return final_; }

 private:
  std::filesystem::path final_, tmp_;
  bool committed_ = false;
};

// Writes `content` to `file` through `file.tmp-<pid>` and a rename.
void write_file_atomic(const std::filesystem::path& file, const std::string& content);

}  // namespace platoon::io
