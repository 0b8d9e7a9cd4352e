#include "resume.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "platoon/core/error.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/claim.hpp"
#include "platoon/sweep/case.hpp"
#include "platoon/sweep/outcome.hpp"

#ifndef PLATOON_VERSION
#error "PLATOON_VERSION is set by sweep/CMakeLists.txt"
#endif

namespace platoon::sweep::detail {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

// What the lines of results.jsonl hold; raise it when a record's meaning changes, so that a
// sweep started under the old one is not continued under the new.
constexpr int kResultsFormat = 1;

// FNV-1a 64 of a text, as 16 hex digits: enough to tell two inputs apart.
std::string digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return io::hex64(h);
}

// What is wrong with `l` as this spec's record of case k ("" when nothing).
std::string line_problem(const json& l, const SweepSpec& spec, std::uint64_t k) {
  if (!l.contains("status") || !l["status"].is_string()) return "it has no status";
  const std::string status = l["status"].get<std::string>();
  if (status == "invalid") {  // refused when drawn, or by the run (its event budget, memory)
    if (!l.contains("error") || !l["error"].is_string()) return "an invalid case without its error";
    return "";
  }
  Case c;
  try {
    c = make_case(spec, k);
  } catch (const InputError&) {
    return "the spec draws an invalid scenario for this case, but the line has a run";
  }
  if (status != "ok" && status != "diverged")
    return "status must be ok, diverged or invalid, got '" + status + "'";
  const auto is = [&](const char* key, auto&& pred) { return l.contains(key) && pred(l[key]); };
  const auto number_or_null = [](const json& v) { return v.is_number() || v.is_null(); };
  if (!is("seed", [&](const json& v) { return v == io::hex64(c.seed); }))
    return fmt::format("its seed is not case {}'s ({}): the line is another sweep's", k,
                       io::hex64(c.seed));
  if (!is("params", [&](const json& v) { return v == params_json(c); }))
    return fmt::format("its drawn values are not the spec's for case {} ({})", k,
                       params_json(c).dump());
  if (!is("fingerprint", [](const json& v) { return v.is_string(); }))
    return "fingerprint must be a string";
  if (!is("events", [](const json& v) { return v.is_number_unsigned(); }))
    return "events must be a whole number";
  if (!is("triggering_ratio_percent", [](const json& v) {
        if (!v.is_array()) return false;
        for (const json& x : v)
          if (!x.is_number()) return false;
        return true;
      }))
    return "triggering_ratio_percent must be a list of numbers";
  if (status == "diverged" && !is("divergence", [](const json& v) { return v.is_string(); }))
    return "a diverged case without its divergence";
  if (!is("min_inter_event_time", number_or_null)) return "min_inter_event_time must be a number";
  if (!is("max_long_error", [](const json& v) { return v.is_number(); }))
    return "max_long_error must be a number";
  if (!is("claims", [](const json& v) { return v.is_object(); })) return "claims must be a mapping";
  if (spec.metrics_only && !l["claims"].empty()) return "mode: metrics records no claims";
  for (const auto& item : l["claims"].items()) {
    const std::string& id = item.key();
    const json& cj = item.value();  // (named: clang 14 cannot capture a structured binding)
    if (!spec.claims.empty() &&
        std::find(spec.claims.begin(), spec.claims.end(), id) == spec.claims.end())
      return "claim '" + id + "' is not one of the spec's claims";
    const auto field = [&](const char* key, auto&& pred) {
      return cj.is_object() && cj.contains(key) && pred(cj[key]);
    };
    if (!field("pass", [](const json& v) { return v.is_boolean(); }) ||
        !field("asserted", [](const json& v) { return v.is_number_unsigned(); }) ||
        !field("failed", [](const json& v) { return v.is_number_unsigned(); }))
      return "claims." + id + " must have pass (true or false), asserted and failed (counts)";
    if ((cj.contains("worst_margin") && !number_or_null(cj["worst_margin"])) ||
        (cj.contains("worst_vehicle") && !cj["worst_vehicle"].is_number_integer()) ||
        (cj.contains("worst_what") && !cj["worst_what"].is_string()))
      return "claims." + id + ": worst_margin, worst_vehicle, worst_what of the wrong type";
  }
  return "";
}

}  // namespace

json sweep_identity(const SweepSpec& spec) {
  std::vector<std::string> claims = spec.claims;
  if (claims.empty() && !spec.metrics_only)
    for (const proofs::Claim* c : proofs::claims().all())
      if (c->by_default()) claims.emplace_back(c->name());
  return {{"results_format", kResultsFormat},
          {"platoon_version", PLATOON_VERSION},
          {"spec", digest(spec.text)},
          {"base_scenario", digest(io::to_yaml_string(spec.base_scenario))},
          {"mode", spec.metrics_only ? "metrics" : "claims"},
          {"claims", claims}};
}

void check_identity(const fs::path& dir, const SweepSpec& spec) {
  const fs::path file = dir / "identity.json";
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError("--resume", "'" + dir.string() +
                                     "' has no identity.json (started by an older platoon, or "
                                     "not a sweep folder): what determined its cases cannot be "
                                     "checked; start the sweep anew in another --out");
  const json had = json::parse(io::read_file(file), nullptr, false);
  const json now = sweep_identity(spec);
  if (!had.is_object())
    throw InputError("--resume", file.string() + " is not a sweep identity (not JSON)");
  const auto said = [](const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  for (const auto& [key, value] : now.items()) {
    if (had.contains(key) && had[key] == value) continue;
    const std::string was = had.contains(key) ? said(had[key]) : "(none)";
    std::string what;
    if (key == "base_scenario")
      what = "the base scenario (base: " + spec.base + ") changed since the sweep was started";
    else if (key == "spec")
      what = "the spec's text changed";
    else if (key == "claims")
      what = "the claims differ (started with " + was + ", now " + said(value) + ")";
    else if (key == "mode")
      what = "the mode differs (started with " + was + ", now " + said(value) + ")";
    else if (key == "platoon_version")
      what = "it was started by platoon " + was + ", this is " + said(value);
    else
      what = "its results format is " + was + ", this platoon writes " + said(value);
    throw InputError("--resume", "cannot continue '" + dir.string() + "': " + what +
                                     "; its cases would mix with these. Start it anew in "
                                     "another --out");
  }
}

std::vector<json> read_results(const fs::path& p, const SweepSpec& spec, bool check) {
  return parse_results(io::read_file(p), p.string(), spec, check);
}

std::vector<json> parse_results(const std::string& text, const std::string& origin,
                                const SweepSpec& spec, bool check) {
  std::vector<json> out;
  std::vector<std::size_t> line_of(spec.cases, 0);  // the kept line of each case (1-based)
  std::vector<std::size_t> slot(spec.cases, 0);
  std::size_t start = 0, number = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    ++number;
    const auto where = [&](const std::string& what) {
      return InputError("--resume", fmt::format("{} line {}: {}; remove the line (its case "
                                                "runs again) or start the sweep anew",
                                                origin, number, what));
    };
    json l = json::parse(text.begin() + static_cast<std::ptrdiff_t>(start),
                         text.begin() + static_cast<std::ptrdiff_t>(nl), nullptr, false);
    if (l.is_discarded() || !l.is_object() || !l.contains("index") ||
        !l["index"].is_number_unsigned())
      throw where("not a sweep result");
    const auto k = l["index"].get<std::uint64_t>();
    if (k >= spec.cases)
      throw where(fmt::format("case {}, beyond the spec's {} cases", k, spec.cases));
    if (line_of[k] != 0) {
      if (out[slot[k]] == l) continue;  // the same record twice
      throw where(fmt::format("a second, different record of case {} (the first is line {})", k,
                              line_of[k]));
    }
    if (check)
      if (const std::string problem = line_problem(l, spec, k); !problem.empty())
        throw where(fmt::format("case {}: {}", k, problem));
    line_of[k] = number;
    slot[k] = out.size();
    out.push_back(std::move(l));
  }
  return out;
}

FolderLock::FolderLock(const fs::path& dir, const std::string& option) {
  const fs::path file = dir / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(option, "cannot lock '" + dir.string() + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw InputError(option, "cannot lock '" + dir.string() + "': " + std::strerror(err));
    std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "?";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw InputError(option, "'" + dir.string() + "' is in use by another platoon (PID " + holder +
                                 "): wait for it to finish, or stop it first");
  }
  const std::string mine = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, mine.data(), mine.size(), 0) < 0) {
    // The lock holds without the PID; a second process reports "PID ?".
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (removing it would race)
}

}  // namespace platoon::sweep::detail
