#pragma once
// Outputs that are never half-written or mixed (docs/architecture.md "Errors and outputs"):
// everything goes into a temporary sibling folder DIR.partial-<pid> and commit() puts it in
// place with one rename, replacing an existing DIR whole (an atomic exchange), so the folder
// always holds the files of exactly one run. If the run fails or is interrupted before
// commit(), the destructor removes the temporary folder: nothing that looks complete is left.
// Temporary folders of processes that no longer exist (kill -9) are removed by the next run.
#include <filesystem>
#include <fstream>
#include <string>

namespace platoon::io {

class OutputDir {
 public:
  // `option` names the flag in errors (--out). A trailing slash is ignored. An existing DIR is
  // replaced only if it is a platoon output folder (it holds a file `marker`, e.g.
  // summary.json) or empty; anything else is refused, so `--out .` can never wipe a folder.
  // @throws core::InputError when DIR cannot be created or written, or is not replaceable.
  OutputDir(std::filesystem::path final_dir, std::string marker, std::string option = "--out");
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Where to write `name` now (inside the temporary directory). `name` must be a plain file
  // name (no separator, not . or ..): nothing is ever written outside the folder.
  std::filesystem::path path(const std::string& name) const;
  // The temporary folder itself (for tools that write several files into it, e.g. gnuplot).
  const std::filesystem::path& dir() const noexcept { return tmp_; }
  void write_file(const std::string& name, const std::string& content) const;
  // Puts the folder in place: a rename if DIR does not exist, else an atomic exchange with DIR
  // and the removal of the old contents.
  void commit();
  const std::filesystem::path& final_dir() const noexcept { return final_; }

 private:
  std::filesystem::path final_, tmp_;
  std::string option_;
  bool committed_ = false;
};

// A plain file name: non-empty, at most 200 bytes, no '/', no NUL, not "." or "..".
bool is_plain_file_name(const std::string& name) noexcept;

// `p` without a trailing separator and with "." and ".." folded (`out/x/` → `out/x`).
std::filesystem::path normalised_out(const std::filesystem::path& p);

// Writes `content` to `file` through a temporary file beside it and a rename, so `file` is
// either the old or the whole new content. The temporary is created exclusively under a name
// nobody can predict (mkstemp: O_CREAT|O_EXCL, which follows no link), so a link planted
// beside the output is never written through; a link at `file` itself is replaced, not
// followed. @throws core::InputError(option, ...) when `file` is a directory (option: the
// command-line option or field that named it; the path when empty), leaving nothing behind;
// std::runtime_error when the disk refuses (full, file size limit), after removing the
// temporary.
void write_file_atomic(const std::filesystem::path& file, const std::string& content,
                       const std::string& option = "");
// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& file);

}  // namespace platoon::io
