// The sweep engine (docs/sweeps.md): specs validated by name, cases a function of (seed, index)
// alone, results independent of the thread count, loss-free resume, `--case K`.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "platoon/core/error.hpp"
#include "platoon/sweep/case.hpp"
#include "platoon/sweep/outcome.hpp"
#include "platoon/sweep/runner.hpp"
#include "platoon/sweep/stream.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

// 12 short random platoons of 2..5 vehicles under three policies, 2 s each.
const char* const kSpec = R"(name: t
base: linear
cases: 12
seed: 5
vehicles: {count: [2, 5]}
vary:
  duration: {values: [2]}
  metrics.t_settle: {values: [1]}
  trigger.s_sigma: [0.05, 0.2]
  trigger.policy: {values: [self, event, self+guard]}
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("sweep_" + name);
  fs::remove_all(d);
  return d;
}

std::string error_of(const std::string& text) {
  try {
    sweep::parse_spec(text, "t.yaml");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

sweep::SweepResult run(const sweep::SweepSpec& spec, const fs::path& out, int jobs,
                       bool resume = false) {
  sweep::RunOptions o;
  o.out = out;
  o.jobs = jobs;
  o.resume = resume;
  o.progress = false;
  return sweep::run_sweep(spec, o);
}

}  // namespace

// Each kind of bad spec names its field (the CLI turns these into exit 2).
TEST(Sweep, BadSpecsNameTheField) {
  const struct {
    const char* text;
    const char* names;
  } cases[] = {
      {"cases: 3\nvehicels: {count: 3}\n", "did you mean 'vehicles'"},
      {"cases: 0\n", "cases: must be in [1, 10^7]"},
      {"vary: {trigger.s_sigma: [0.1, 0.2]}\n", "cases: missing field"},
      {"cases: 2\nvehicles: {count: [0, 3]}\n", "vehicles.count: must satisfy 1 <= lo"},
      {"cases: 2\nvary: {trigger.s_sigma: [0.3, 0.2]}\n", "vary.trigger.s_sigma: empty range"},
      {"cases: 2\nvary: {trigger.s_sigma: {values: []}}\n", "vary.trigger.s_sigma.values: empty"},
      {"cases: 2\nvary: {trigger.s_sigmaa: [0.1, 0.2]}\n", "vary.trigger.s_sigmaa"},
      {"cases: 2\nvary: {trigger.s_sigma: [0.1, 2]}\n", "vary.trigger.s_sigma: with 2"},
      {"cases: 2\nclaims: [C9]\n", "claims[0]"},
      {"grid: true\nvary: {trigger.s_sigma: [0.1, 0.2]}\n", "a grid steps through value sets"},
      {"cases: 2\nbase: nowhere.yaml\n", "base:"},
      // A key twice, and a second document, were accepted silently (issue 28 item 13).
      {"cases: 2\ncases: 5\n", "the key 'cases' appears twice"},
      {"cases: 2\nvary: {trigger.s_D: [0.1, 0.2], trigger.s_D: [0.3, 0.4]}\n",
       "the key 'vary.trigger.s_D' appears twice"},
      {"cases: 2\n---\ncases: 3\n", "a second YAML document starts here"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.names), std::string::npos) << c.text << "\n-> " << e;
  }
  EXPECT_EQ(error_of(kSpec), "");
}

// A grid enumerates the product of its value sets, the first dimension fastest.
TEST(Sweep, GridEnumeratesEveryCombination) {
  const sweep::SweepSpec s = sweep::parse_spec(
      "grid: true\nvary:\n  trigger.policy: {values: [self, event]}\n"
      "  trigger.s_D: {values: [0.04, 0.05, 0.06]}\n",
      "g.yaml");
  ASSERT_EQ(s.cases, 6u);
  const sweep::Case c = sweep::make_case(s, 3);  // (3 % 2, 3 / 2) = (event, 0.05)
  EXPECT_EQ(c.scenario.trigger.policy, "event");
  EXPECT_EQ(c.scenario.trigger.s_D, 0.05);
}

// The same results.jsonl and summary.json with 1 and 2 threads, and case K alone gives line K.
TEST(Sweep, ResultsIndependentOfThreadsAndCaseReproduces) {
  const sweep::SweepSpec spec = sweep::parse_spec(kSpec, "t.yaml");
  const fs::path a = fresh("j1"), b = fresh("j2");
  EXPECT_FALSE(run(spec, a, 1).interrupted);
  EXPECT_FALSE(run(spec, b, 2).interrupted);
  EXPECT_EQ(slurp(a / "results.jsonl"), slurp(b / "results.jsonl"));
  EXPECT_EQ(slurp(a / "summary.json"), slurp(b / "summary.json"));
  std::istringstream lines(slurp(a / "results.jsonl"));
  std::string line;
  for (int k = 0; k <= 7; ++k) std::getline(lines, line);
  const sweep::Outcome o = sweep::run_case(spec, sweep::make_case(spec, 7));
  EXPECT_EQ(sweep::line_text(o.line), line);
}

// The stream (the Python iterator) hands out exactly results.jsonl's lines, in index order, with
// 1 or 3 threads; stopped early it ends without hanging.
TEST(Sweep, StreamGivesTheResultsLinesInOrder) {
  const sweep::SweepSpec spec = sweep::parse_spec(kSpec, "t.yaml");
  const fs::path a = fresh("stream");
  ASSERT_FALSE(run(spec, a, 2).interrupted);
  std::string expected = slurp(a / "results.jsonl");
  for (int jobs : {1, 3}) {
    sweep::CaseStream stream(spec, jobs);
    std::string got;
    sweep::Outcome o;
    for (sweep::CaseStream::Status st; (st = stream.next(o, std::chrono::milliseconds(50))) !=
                                       sweep::CaseStream::Status::finished;)
      if (st == sweep::CaseStream::Status::ready) got += sweep::line_text(o.line) + "\n";
    EXPECT_EQ(got, expected) << jobs << " threads";
  }
  sweep::CaseStream early(spec, 2);
  early.stop();  // the destructor joins the workers
}

// `mode: metrics` runs the same cases without the recording and the claims: the same
// fingerprints, triggering ratios, and the same minimum inter-event time and tracking error as
// C1 and C3 measure from the recording; and it refuses a claims list.
TEST(Sweep, MetricsModeMeasuresWhatTheClaimsMeasure) {
  const sweep::SweepSpec full = sweep::parse_spec(kSpec, "t.yaml");
  const sweep::SweepSpec lean = sweep::parse_spec(std::string(kSpec) + "mode: metrics\n", "t.yaml");
  EXPECT_TRUE(lean.metrics_only);
  for (std::uint64_t k = 0; k < full.cases; ++k) {
    const nlohmann::json a = sweep::run_case(full, sweep::make_case(full, k)).line;
    const nlohmann::json b = sweep::run_case(lean, sweep::make_case(lean, k)).line;
    EXPECT_FALSE(a["claims"].empty());
    EXPECT_TRUE(b["claims"].empty());
    for (const char* key : {"fingerprint", "events", "params", "triggering_ratio_percent",
                            "min_inter_event_time", "max_long_error", "status"})
      EXPECT_EQ(a[key], b[key]) << "case " << k << " " << key;
  }
  EXPECT_NE(error_of(std::string(kSpec) + "mode: metrics\nclaims: [C1]\n").find("claims:"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kSpec) + "mode: fast\n").find("mode: must be claims"),
            std::string::npos);
}

// Resume after a kill: the cases with a complete line are kept, a line cut short is redone,
// nothing is lost or duplicated; and a folder holding a sweep is not overwritten.
TEST(Sweep, ResumeRedoesOnlyWhatIsMissing) {
  const sweep::SweepSpec spec = sweep::parse_spec(kSpec, "t.yaml");
  const fs::path whole = fresh("whole"), cut = fresh("cut");
  run(spec, whole, 2);
  const std::string all = slurp(whole / "results.jsonl");
  // A folder as a kill -9 leaves it: 5 complete lines, in another order, and half a sixth.
  std::vector<std::string> l;
  std::istringstream in(all);
  for (std::string x; std::getline(in, x);) l.push_back(x);
  ASSERT_EQ(l.size(), 12u);
  fs::create_directories(cut);
  std::ofstream(cut / "sweep.yaml") << kSpec;
  fs::copy_file(whole / "identity.json", cut / "identity.json");
  std::ofstream(cut / "results.jsonl") << l[3] << "\n"
                                       << l[0] << "\n"
                                       << l[9] << "\n"
                                       << l[4] << "\n"
                                       << l[11] << "\n"
                                       << l[6].substr(0, l[6].size() / 2);
  EXPECT_THROW(run(spec, cut, 2), core::InputError);  // not without --resume
  const sweep::SweepResult r = run(spec, cut, 2, true);
  EXPECT_EQ(r.done_before, 5u);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(slurp(cut / "results.jsonl"), all);
  // A different spec does not resume this folder.
  sweep::SweepSpec other = spec;
  other.text += "# changed\n";
  EXPECT_THROW(run(other, cut, 1, true), core::InputError);
}

namespace {

// A sweep of kSpec cut after its first `keep` lines (as an interrupt leaves it), and the lines.
std::vector<std::string> cut_sweep(const sweep::SweepSpec& spec, const fs::path& dir,
                                   std::size_t keep) {
  run(spec, dir, 2);
  std::vector<std::string> l;
  std::istringstream in(slurp(dir / "results.jsonl"));
  for (std::string x; std::getline(in, x);) l.push_back(x);
  std::ofstream out(dir / "results.jsonl", std::ios::trunc);
  for (std::size_t k = 0; k < keep; ++k) out << l[k] << "\n";
  return l;
}

std::string resume_error(const sweep::SweepSpec& spec, const fs::path& dir) {
  try {
    run(spec, dir, 1, true);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(resumed)";
}

void write_lines(const fs::path& dir, const std::vector<std::string>& lines) {
  std::ofstream out(dir / "results.jsonl", std::ios::trunc);
  for (const std::string& l : lines) out << l << "\n";
}

}  // namespace

// A resume refuses what would mix two sweeps (issue 28 item 1): a base scenario file changed
// since the start, another platoon version, a folder without its identity.
TEST(Sweep, ResumeRefusesWhatWouldMixTwoSweeps) {
  const fs::path dir = fresh("identity"),
                 base = fs::path(testing::TempDir()) / "identity_base.yaml";
  std::ofstream(base) << "base: linear\nchannel: {delay: 0.01}\n";
  std::string text = kSpec;
  text.replace(text.find("base: linear"), 12, "base: " + base.string());
  const sweep::SweepSpec spec = sweep::parse_spec(text, "t.yaml");
  cut_sweep(spec, dir, 5);
  std::ofstream(base) << "base: linear\nchannel: {delay: 0.02}\n";
  const sweep::SweepSpec changed = sweep::parse_spec(text, "t.yaml");
  EXPECT_NE(resume_error(changed, dir)
                .find("the base scenario (base: " + base.string() +
                      ") changed since the sweep was started"),
            std::string::npos)
      << resume_error(changed, dir);
  EXPECT_EQ(resume_error(spec, dir), "(resumed)");  // the same base again: it continues

  const fs::path old = fresh("identity_old");
  const sweep::SweepSpec plain = sweep::parse_spec(kSpec, "t.yaml");
  cut_sweep(plain, old, 3);
  std::string id = slurp(old / "identity.json");
  id.replace(id.find("\"platoon_version\": \""), 20, "\"platoon_version\": \"9");
  std::ofstream(old / "identity.json", std::ios::trunc) << id;
  EXPECT_NE(resume_error(plain, old).find("it was started by platoon 9"), std::string::npos)
      << resume_error(plain, old);
  fs::remove(old / "identity.json");
  EXPECT_NE(resume_error(plain, old).find("has no identity.json"), std::string::npos);
}

// Every kept line is checked before anything runs (issue 28 item 2): a bare index, a wrongly
// typed field, another sweep's line and two different lines for one case are refused naming
// the file and line; the same line twice is kept once.
TEST(Sweep, ResumeChecksEveryLineItKeeps) {
  const sweep::SweepSpec spec = sweep::parse_spec(kSpec, "t.yaml");
  const fs::path dir = fresh("lines");
  const std::vector<std::string> l = cut_sweep(spec, dir, 0);
  const std::string file = (dir / "results.jsonl").string();
  const auto refused = [&](const std::vector<std::string>& lines, const std::string& line_no,
                           const std::string& what) {
    write_lines(dir, lines);
    const std::string e = resume_error(spec, dir);
    EXPECT_NE(e.find(file + " line " + line_no + ": "), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  refused({l[0], "{\"index\":3}"}, "2", "case 3: it has no status");
  std::string typed = l[1];
  const auto at = typed.find("\"pass\":");
  ASSERT_NE(at, std::string::npos) << typed;
  typed.replace(at, 11, "\"pass\":\"yes\"");
  typed.replace(typed.find("\"yes\"") + 5,
                typed.find_first_of(",}", at + 13) - (typed.find("\"yes\"") + 5), "");
  refused({typed}, "1", "must have pass (true or false)");
  std::string foreign = l[2];
  foreign.replace(foreign.find("\"seed\":\"") + 8, 1, "0");
  if (foreign == l[2]) foreign.replace(foreign.find("\"seed\":\"") + 8, 1, "1");
  refused({foreign}, "1", "the line is another sweep's");
  refused({l[4], l[0], l[4].substr(0, l[4].size() - 1) + ",\"extra\":1}"}, "3",
          "a second, different record of case 4 (the first is line 1)");
  // A case the run refused (its event budget, memory) is `invalid` though the spec draws it.
  write_lines(dir, {R"({"error":"refused by the run","index":0,"status":"invalid"})"});
  EXPECT_EQ(resume_error(spec, dir), "(resumed)");
  write_lines(dir, {l[0], l[0], l[1]});
  EXPECT_EQ(resume_error(spec, dir), "(resumed)");
  EXPECT_EQ(slurp(dir / "results.jsonl").size(), [&] {
    std::size_t n = 0;
    for (const std::string& x : l) n += x.size() + 1;
    return n;
  }());
}

// A second sweep on a folder in use is refused naming the holder's PID (issue 28 item 10).
TEST(Sweep, AFolderInUseIsRefusedNamingItsHolder) {
  const sweep::SweepSpec spec = sweep::parse_spec(kSpec, "t.yaml");
  const fs::path dir = fresh("locked");
  cut_sweep(spec, dir, 2);
  const int fd = ::open((dir / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  const pid_t child = ::fork();
  if (child == 0) {  // holds the lock (flock is per open file: another process must hold it)
    const int own = ::open((dir / ".lock").c_str(), O_RDWR);
    ::flock(own, LOCK_EX);
    const std::string pid = "424242\n";
    ::pwrite(own, pid.data(), pid.size(), 0);
    ::pause();
    ::_exit(0);
  }
  for (int i = 0; i < 200 && slurp(dir / ".lock").find("424242") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_NE(resume_error(spec, dir).find("is in use by another platoon (PID 424242)"),
            std::string::npos)
      << resume_error(spec, dir);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ::close(fd);
  EXPECT_EQ(resume_error(spec, dir), "(resumed)");  // released with its holder
}

// `certify: STEP`: PLAD01's benchmark loop over two leader decelerations, every BND bound and C6
// certified in each case, the lines counting them and the summary saying so; without it, the
// same spec's lines have no count. A step outside (0, 1] is refused naming the field.
TEST(Sweep, CertifyCountsTheCertifiedVerdicts) {
  const std::string base = "name: cert\nbase: " + std::string(PLATOON_SOURCE_DIR) +
                           "/examples/benchmarks/arch-plad01.yaml\ncases: 2\nclaims: [bounds, C6]\n"
                           "vary:\n  trigger.policy: {values: [continuous]}\n"
                           "  controller.lti.timeout: {values: [0]}\n"
                           "  reference.x.segments[1].v_end: [12, 16]\n";
  const sweep::SweepSpec spec = sweep::parse_spec(base + "certify: 0.05\n", "t.yaml");
  const fs::path out = fresh("certify");
  EXPECT_FALSE(run(spec, out, 2).interrupted);
  std::istringstream lines(slurp(out / "results.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json l = nlohmann::json::parse(line);
    EXPECT_EQ(l["claims"]["bounds"]["certified"], 9) << line;
    EXPECT_EQ(l["claims"]["C6"]["certified"], 1) << line;
    ++n;
  }
  EXPECT_EQ(n, 2);
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["claims"]["bounds"]["certified_cases"], 2);
  const sweep::Outcome plain =
      sweep::run_case(sweep::parse_spec(base, "t.yaml"), sweep::make_case(spec, 0));
  EXPECT_FALSE(plain.line["claims"]["bounds"].contains("certified")) << plain.line.dump();
  EXPECT_NE(error_of(base + "certify: 0\n").find("certify"), std::string::npos);
  EXPECT_NE(error_of(base + "certify: 2\n").find("(0, 1]"), std::string::npos);
}
