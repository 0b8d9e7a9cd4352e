#include "platoon/sweep/runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "execution.hpp"
#include "out_folder.hpp"
#include "platoon/core/error.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/interrupt.hpp"
#include "platoon/sweep/case.hpp"
#include "platoon/sweep/outcome.hpp"
#include "progress.hpp"
#include "resume.hpp"
#include "summary.hpp"

namespace platoon::sweep {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

void write_lines(const fs::path& p, const std::vector<json>& lines) {
  std::string text;
  for (const json& l : lines) text += line_text(l) + "\n";
  io::write_file_atomic(p, text);
}

std::map<std::string, int> failed_claims(const json& line) {
  std::map<std::string, int> f;
  if (line.contains("claims"))
    for (const auto& [id, c] : line["claims"].items())
      if (!c["pass"].get<bool>()) f[id] = 1;
  if (line.value("status", "ok") != "ok") f[line.value("status", "?")] = 1;
  return f;
}

}  // namespace

namespace detail {

void check_fresh_folder(const fs::path& dir, const std::vector<fs::path>& markers,
                        const std::string& what) {
  std::error_code ec;
  for (const fs::path& m : markers)
    if (fs::exists(m, ec))
      throw InputError("--out", "'" + dir.string() + "' holds " + what +
                                    " already: --resume continues it, or choose another --out");
  if (!fs::exists(dir, ec)) return;
  bool empty = fs::is_directory(dir, ec);
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != ".lock") empty = false;
  if (ec || !empty)  // unreadable: not known to be empty
    throw InputError("--out", "'" + dir.string() + "' exists and is not an empty folder");
}

Outcome outcome_of(const SweepSpec& spec, std::uint64_t k) {
  try {
    return run_case(spec, make_case(spec, k));
  } catch (const InputError& e) {  // a drawn combination the scenario refuses
    Outcome oc;
    oc.line = {{"index", k}, {"status", "invalid"}, {"error", e.what()}};
    oc.failed = true;
    return oc;
  }
}

void run_threads(const SweepSpec& spec, const std::vector<std::uint64_t>& todo, int jobs,
                 const Record& record, std::atomic<std::size_t>* shared_next) {
  std::atomic<std::size_t> own_next{0};
  std::atomic<std::size_t>& next = shared_next ? *shared_next : own_next;
  std::atomic<bool> stop{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&](int thread) {
    for (std::size_t t; !stop && !rt::interrupt_request().load() && (t = next++) < todo.size();) {
      try {
        record(outcome_of(spec, todo[t]), thread);
      } catch (const rt::Interrupted&) {
        stop = true;  // this case has no line: --resume runs it again
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker, j);
  worker(0);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace detail

SweepResult run_sweep(const SweepSpec& spec, const RunOptions& o) {
  const fs::path dir = o.out;
  const fs::path results = dir / "results.jsonl", spec_copy = dir / "sweep.yaml";
  std::error_code ec;
  const auto fresh = [&] { detail::check_fresh_folder(dir, {spec_copy, results}, "a sweep"); };
  if (o.resume) {
    if (!fs::exists(spec_copy, ec))
      throw InputError("--resume",
                       "'" + dir.string() + "' holds no sweep to resume (no sweep.yaml)");
  } else if (fs::exists(dir, ec)) {
    fresh();
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out", "cannot create '" + dir.string() + "': " + ec.message());
  // One sweep at a time in a folder; the checks again once it is ours.
  const detail::FolderLock lock(dir, o.resume ? "--resume" : "--out");
  if (o.resume) {
    if (io::read_file(spec_copy) != spec.text)
      throw InputError("--resume", "the spec differs from the one '" + dir.string() +
                                       "' was started with (sweep.yaml); resume with that one");
    detail::check_identity(dir, spec);
  } else {
    fresh();
    io::write_file_atomic(dir / "identity.json", detail::sweep_identity(spec).dump(2) + "\n");
    io::write_file_atomic(spec_copy, spec.text);
  }

  std::vector<bool> have(spec.cases, false);
  std::uint64_t done_before = 0;
  {
    // The kept lines are on disk again by the end of this block and not held while the cases
    // run: the soak's resumed ranks held ~100 MB for 10^4 of them (docs/verification.md).
    const std::vector<json> done =
        fs::exists(results) ? detail::read_results(results, spec) : std::vector<json>{};
    write_lines(results, done);  // without a cut-off last line: appends start on a fresh line
    for (const json& l : done) have[l["index"].get<std::uint64_t>()] = true;
    done_before = done.size();
  }
  std::vector<std::uint64_t> todo;
  for (std::uint64_t k = 0; k < spec.cases; ++k)
    if (!have[k]) todo.push_back(k);

  SweepResult r;
  r.cases = spec.cases;
  r.done_before = done_before;
  detail::Progress progress(spec.cases, done_before, o.progress);
  {
    detail::LineFile out(results), timing(dir / "timing.jsonl");
    const detail::Record record = [&](const Outcome& oc, int worker) {
      out.append(line_text(oc.line));
      timing.append(
          json{{"index", oc.line["index"]}, {"wall_seconds", oc.wall_seconds}, {"worker", worker}}
              .dump());
      progress.case_done(failed_claims(oc.line));
    };
    const int jobs = clamp_jobs(o.jobs);
    if (o.mpi)
      detail::run_mpi(spec, todo, jobs, record);
    else
      detail::run_threads(spec, todo, jobs, record);
    progress.finish();
  }
  // The lines this run wrote, and those it checked before: not checked again.
  std::vector<json> lines = detail::read_results(results, spec, /*check=*/false);
  if (lines.size() < spec.cases) {
    r.interrupted = true;
    return r;
  }
  // Complete: in index order, so the file is the same whatever the thread count or order.
  std::sort(lines.begin(), lines.end(), [](const json& a, const json& b) {
    return a["index"].get<std::uint64_t>() < b["index"].get<std::uint64_t>();
  });
  write_lines(results, lines);
  for (const json& l : lines)
    if (!failed_claims(l).empty()) {
      ++r.failed;
      const std::uint64_t k = l["index"].get<std::uint64_t>();
      if (l.value("status", "ok") == "invalid") continue;  // no scenario to save
      io::write_file_atomic(dir / fmt::format("failing-case-{}.yaml", k),
                            io::to_yaml_string(make_case(spec, k).scenario));
    }
  const json summary = detail::summary_json(lines);
  io::write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  r.summary_text = detail::summary_text(summary);
  return r;
}

}  // namespace platoon::sweep
