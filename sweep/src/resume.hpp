#pragma once
// Internal to sweep: what a resumed sweep trusts (docs/sweeps.md "Interrupt and resume").
// A sweep folder holds what determines its cases besides the spec's text — the base scenario
// as read, the claims, the mode, the platoon version and the results format — in
// identity.json, and a resume refuses to continue when any of it differs. Every line of
// results.jsonl it keeps is checked against the case it claims to be (its seed and draws
// recomputed from the spec) and against the record's schema before anything runs. A lock on
// the folder keeps a second sweep out while one runs.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "platoon/sweep/spec.hpp"

namespace platoon::sweep::detail {

// What identity.json holds for this spec.
nlohmann::json sweep_identity(const SweepSpec& spec);
// @throws core::InputError("--resume") naming what differs between the folder's
// identity.json and this spec's (or that there is none).
void check_identity(const std::filesystem::path& dir, const SweepSpec& spec);

// The complete lines of results.jsonl, one per case index. A last line without its newline (a
// kill cut it short) is dropped and redone; a repeated identical line is kept once.
// @throws core::InputError("--resume") naming the file and line of a line that is not this
// spec's record of its case, or of two different lines for one case.
// check = false: only the index of each line (lines this process wrote or checked).
std::vector<nlohmann::json> read_results(const std::filesystem::path& p, const SweepSpec& spec,
                                         bool check = true);
// The same from the file's text (`origin` names it in messages; fuzz/ feeds it directly).
std::vector<nlohmann::json> parse_results(const std::string& text, const std::string& origin,
                                          const SweepSpec& spec, bool check = true);

// An exclusive lock (flock) on DIR/.lock, held while the object lives; the file holds the
// holder's PID. @throws core::InputError(option) naming the PID when another process holds it.
class FolderLock {
 public:
  FolderLock(const std::filesystem::path& dir, const std::string& option);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace platoon::sweep::detail
