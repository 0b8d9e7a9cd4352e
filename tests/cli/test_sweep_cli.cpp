// `platoon sweep` end to end (docs/sweeps.md): a sweep killed with SIGKILL part-way and resumed
// gives exactly the lines of an uninterrupted one; bad specs exit 2 naming the field.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& args) {
  const int st =
      std::system((std::string(PLATOON_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

struct Result {
  int code;
  std::string err;
};
// `platoon ARGS` run from `cwd`, with its stderr.
Result run_in(const fs::path& cwd, const std::string& args) {
  const fs::path err =
      fs::path(testing::TempDir()) / ("sweep_cli_err_" + std::to_string(::getpid()));
  const int st = std::system(("cd '" + cwd.string() + "' && " + std::string(PLATOON_BINARY) + " " +
                              args + " >/dev/null 2>'" + err.string() + "'")
                                 .c_str());
  Result r{WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(err)};
  fs::remove(err);
  return r;
}

std::size_t lines_in(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST(SweepCli, KilledAndResumedEqualsUninterrupted) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << "name: k\ncases: 40\nseed: 3\nvehicles: {count: [2, 4]}\n"
                         "vary:\n  duration: {values: [2]}\n  metrics.t_settle: {values: [1]}\n"
                         "  trigger.s_D: [0.03, 0.1]\n";
  ASSERT_EQ(run("sweep " + spec.string() + " -q -j 2 --out " + (dir / "whole").string()), 3);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(PLATOON_BINARY, PLATOON_BINARY, "sweep", spec.c_str(), "-q", "-j", "2", "--out",
          (dir / "cut").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once some cases are written, mid-sweep (a generous wait; no timing is asserted).
  for (int i = 0; i < 600 && lines_in(dir / "cut" / "results.jsonl") < 8; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  const std::size_t kept = lines_in(dir / "cut" / "results.jsonl");
  EXPECT_GE(kept, 8u);
  EXPECT_LT(kept, 40u) << "the sweep finished before it was killed: nothing was tested";
  EXPECT_FALSE(fs::exists(dir / "cut" / "summary.json"));  // nothing looks complete
  EXPECT_EQ(run("sweep " + spec.string() + " -q --out " + (dir / "cut").string()), 2);
  EXPECT_EQ(
      run("sweep " + spec.string() + " -q -j 1 --out " + (dir / "cut").string() + " --resume"), 3);
  EXPECT_EQ(slurp(dir / "cut" / "results.jsonl"), slurp(dir / "whole" / "results.jsonl"));
  EXPECT_EQ(slurp(dir / "cut" / "summary.json"), slurp(dir / "whole" / "summary.json"));
}

// SIGTERM to `sweep` or to `verify --random` exited 130, SIGINT's code: it is 143, as for every
// other command (docs: exit codes), and the interruption is said.
TEST(SweepCli, SigtermExits143) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_term";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << "name: t\ncases: 400\nseed: 3\nvehicles: {count: [2, 4]}\n"
                         "vary:\n  duration: {values: [2]}\n  metrics.t_settle: {values: [1]}\n";
  const std::vector<std::vector<std::string>> commands = {
      {"sweep", spec.string(), "-q", "-j", "1", "--out", (dir / "s").string()},
      {"verify", "--random", "400", "--duration", "2", "-j", "1", "--out", (dir / "v").string()}};
  for (const auto& args : commands) {
    const fs::path results = fs::path(args.back()) / "results.jsonl";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      std::vector<char*> argv = {const_cast<char*>(PLATOON_BINARY)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      execv(PLATOON_BINARY, argv.data());
      _exit(127);
    }
    // Once it is running cases (a generous wait; no timing is asserted).
    for (int i = 0; i < 600 && lines_in(results) < 2; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFEXITED(st)) << args[0];
    EXPECT_EQ(WEXITSTATUS(st), 143) << args[0];
    EXPECT_LT(lines_in(results), 400u) << args[0] << " finished before the signal";
  }
}

TEST(SweepCli, BadSpecExitsTwo) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "cases: 3\nvary: {trigger.s_D: [1, 0]}\n";
  EXPECT_EQ(run("sweep " + (dir / "bad.yaml").string()), 2);
  EXPECT_EQ(run("sweep " + (dir / "missing.yaml").string()), 2);
  EXPECT_EQ(run("sweep " + (dir / "bad.yaml").string() + " --case 9"), 2);
}

// A spec named `..` or `.` wrote the sweep into the current folder (out/.. is .): refused, as
// for scenario names, naming the field, and nothing is written.
TEST(SweepCli, ASpecNamedDotDotIsRefused) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_dotdot";
  fs::remove_all(dir);
  fs::create_directories(dir / "work");
  for (const char* name : {"..", "."}) {
    std::ofstream(dir / "spec.yaml")
        << "name: '" << name << "'\ncases: 2\nvary: {trigger.s_D: [0.03, 0.1]}\n";
    const Result r = run_in(dir / "work", "sweep " + (dir / "spec.yaml").string() + " -q");
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find("name: must be"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(dir / "work")) << name;
  }
}

// `--report` on a folder that is not a finished sweep's, or that cannot take the report, exits
// 2 naming the option and the file (it was exit 1, "internal error: json parse_error"), and
// leaves no figure or temporary behind.
TEST(SweepCli, ReportOnAMalformedFolderExitsTwoAndLeavesNothing) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_report_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml") << "name: r\ncases: 3\nseed: 2\nvary:\n"
                                      "  duration: {values: [1]}\n"
                                      "  metrics.t_settle: {values: [0.5]}\n";
  const fs::path good = dir / "good";
  ASSERT_NE(run("sweep " + (dir / "spec.yaml").string() + " -q --out " + good.string()), 2);
  const auto files = [](const fs::path& d) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(d)) names.insert(e.path().filename().string());
    return names;
  };
  const struct {
    const char* name;
    std::function<void(const fs::path&)> spoil;
    const char* says;
  } cases[] = {
      {"summary", [](const fs::path& d) { std::ofstream(d / "summary.json") << "garbage"; },
       "summary.json: not a JSON object"},
      {"summary-fields", [](const fs::path& d) { std::ofstream(d / "summary.json") << "{}"; },
       "summary.json"},
      {"line",
       [](const fs::path& d) { std::ofstream(d / "results.jsonl", std::ios::app) << "{\n"; },
       "results.jsonl line 4"},
      {"line-type",
       [](const fs::path& d) {
         std::ofstream(d / "results.jsonl", std::ios::app) << "{\"index\":\"x\"}\n";
       },
       "results.jsonl line 4"},
      {"html-dir", [](const fs::path& d) { fs::create_directory(d / "report.html"); },
       "report.html' is a directory"},
  };
  for (const auto& c : cases) {
    const fs::path d = dir / c.name;
    fs::copy(good, d, fs::copy_options::recursive);
    c.spoil(d);
    const auto before = files(d);
    const Result r = run_in(dir, "sweep --report " + d.string());
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("--report"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(files(d), before) << c.name << ": the report left files behind";
  }
}

// A spec's value set is validated in linear time (a 90,000-value set in seconds, where 10^5
// took minutes), and a spec file over 1 MiB is refused before it is read.
TEST(SweepCli, HugeSpecsAreValidatedInLinearTimeOrRefused) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_huge";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto spec = [&](const char* name, int n) {
    std::ofstream f(dir / name);
    f << "name: huge\ncases: 2\nvary:\n  trigger.s_sigma: {values: [";
    for (int i = 0; i < n; ++i) f << (i ? ", " : "") << "0." << 10000 + i;
    f << "]}\n";
  };
  spec("ok.yaml", 90000);  // 720 kB
  Result r = run_in(dir, "sweep ok.yaml --case 1");
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.code << ": " << r.err;  // accepted: it ran
  spec("big.yaml", 150000);                                            // 1.2 MB
  r = run_in(dir, "sweep big.yaml --case 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("at most 1 MiB"), std::string::npos) << r.err;
  // And one value out of range among them is named.
  spec("bad.yaml", 20000);
  std::ofstream(dir / "bad.yaml", std::ios::app) << "  trigger.s_D: {values: [0.05, -1]}\n";
  r = run_in(dir, "sweep bad.yaml --case 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("trigger.s_D: must be in (0, 10000]"), std::string::npos) << r.err;
}

// `--report DIR`: the figures and a self-contained report.html, rendered by headless Chromium to
// a PNG that is not blank (far larger than a blank page's screenshot at the same size).
TEST(SweepCli, ReportRendersAndIsNotBlank) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_report";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml")
      << "name: r\ncases: 12\nseed: 4\nvehicles: {count: [2, 6]}\n"
         "vary:\n  duration: {values: [2]}\n"
         "  metrics.t_settle: {values: [1]}\n"
         "  trigger.s_sigma: [0.05, 0.3]\n  trigger.s_D: [0.02, 0.2]\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(run("sweep " + (dir / "spec.yaml").string() + " -q --out " + out.string()), 3);
  EXPECT_EQ(run("sweep --report " + (dir / "nowhere").string()), 2);
  ASSERT_EQ(run("sweep --report " + out.string()), 0);
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("Pass rate"), std::string::npos);
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not installed: report.html has no figures to render";
  std::size_t svgs = 0;
  // The static figures, inline (the interactive charts' JavaScript has "<svg" too).
  for (std::size_t at = 0; (at = html.find("<figure><svg", at)) != std::string::npos; ++at) ++svgs;
  EXPECT_EQ(svgs, 5u);  // pass rate, ratio vs s_sigma, vs s_D, min interval, trade-off
  EXPECT_TRUE(fs::exists(out / "report_tradeoff.png"));
  if (std::system("command -v chromium-headless-shell >/dev/null 2>&1") != 0)
    GTEST_SKIP()
        << "chromium-headless-shell is not installed (scripts/install-deps.sh installs it)";
  std::ofstream(dir / "blank.html") << "<!DOCTYPE html><html><body></body></html>\n";
  auto shot = [&](const fs::path& page, const fs::path& png) {
    return std::system(("chromium-headless-shell --no-sandbox --headless --disable-gpu "
                        "--window-size=1100,3000 --screenshot=" +
                        png.string() + " file://" + page.string() + " >/dev/null 2>&1")
                           .c_str()) == 0 &&
           fs::exists(png);
  };
  if (!shot(dir / "blank.html", dir / "blank.png"))
    GTEST_SKIP() << "headless Chromium cannot start here (it needs --no-sandbox as root)";
  ASSERT_TRUE(shot(out / "report.html", dir / "report.png"));
  EXPECT_GT(fs::file_size(dir / "report.png"), 10 * fs::file_size(dir / "blank.png"))
      << "report.png is about as small as a blank page";
}

// The report's review findings (issue 27), seen in what it writes: s_σ is not gnuplot's
// "s_s igma", N has whole-number ticks with room either side, the claims' pass-rate lines are
// set side by side, a varied policy gets its own colour, the Pareto points their case index;
// report.html shows the spec, each claim's title and links to the failing cases' YAML, and
// explains ratios above 100 %; a metrics-mode sweep gets no (blank) pass-rate figure.
TEST(SweepCli, ReportShowsTheSpecTheClaimsAndThePolicies) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_report_fixes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml")
      << "name: fixes\ncases: 12\nseed: 4\nvehicles: {count: [2, 5]}\n"
         "vary:\n  duration: {values: [2]}\n  metrics.t_settle: {values: [1]}\n"
         "  trigger.policy: {values: [self, periodic, event]}\n  trigger.s_sigma: [0.05, 0.3]\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(run("sweep " + (dir / "spec.yaml").string() + " -q --out " + out.string()), 3);
  ASSERT_EQ(run("sweep --report " + out.string()), 0);
  const std::string gp = slurp(out / "report.gp");
  EXPECT_NE(gp.find("s_{σ}"), std::string::npos);
  EXPECT_EQ(gp.find("s_sigma'"), std::string::npos) << "enhanced text would render s_s igma";
  {  // half a vehicle either side of the N drawn, a tick per vehicle count
    const std::size_t at = gp.find("set xrange [");
    ASSERT_NE(at, std::string::npos);
    const std::string line = gp.substr(at, gp.find('\n', at) - at);
    EXPECT_NE(line.find(".5:"), std::string::npos) << line;
    EXPECT_EQ(line.substr(line.size() - 3), ".5]") << line;
    EXPECT_EQ(gp.compare(gp.find('\n', at) + 1, 12, "set xtics 1\n"), 0);
  }
  EXPECT_NE(gp.find("using ($1 + -"), std::string::npos) << "the claims are not dodged";
  for (const char* policy : {"'event'", "'periodic'", "'self'"})
    EXPECT_NE(gp.find(std::string("title ") + policy + " noenhanced"), std::string::npos) << policy;
  EXPECT_NE(gp.find("with labels offset"), std::string::npos) << "Pareto points unlabelled";
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("<h2>Spec</h2>\n<pre>name: fixes"), std::string::npos);
  EXPECT_NE(html.find("Zeno-freedom: a strictly positive minimum inter-event time"),
            std::string::npos);
  EXPECT_NE(html.find("It can exceed 100 %"), std::string::npos);
  std::size_t links = 0;
  for (std::size_t at = 0; (at = html.find("<a href='failing-case-", at)) != std::string::npos;
       ++at) {
    ++links;
    const std::size_t end = html.find('\'', at + 9);
    EXPECT_TRUE(fs::exists(out / html.substr(at + 9, end - at - 9)))
        << html.substr(at + 9, end - at - 9);
  }
  EXPECT_GT(links, 0u);

  std::ofstream(dir / "metrics.yaml") << "name: m\ncases: 4\nseed: 4\nmode: metrics\n"
                                         "vary:\n  duration: {values: [2]}\n"
                                         "  metrics.t_settle: {values: [1]}\n";
  const fs::path metrics = dir / "metrics";
  ASSERT_EQ(run("sweep " + (dir / "metrics.yaml").string() + " -q --out " + metrics.string()), 0);
  ASSERT_EQ(run("sweep --report " + metrics.string()), 0);
  EXPECT_FALSE(fs::exists(metrics / "report_pass_rate_vs_n.png"));
  EXPECT_NE(slurp(metrics / "report.html").find("no pass-rate figure"), std::string::npos);
}

// A diverged case's metrics cover the part that ran (its error can be 0 before it stopped): the
// report draws it on no trade-off figure and never on the Pareto front.
TEST(SweepCli, ReportLeavesDivergedCasesOffTheFront) {
  const fs::path dir = fs::path(testing::TempDir()) / "sweep_cli_report_diverged";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml") << "name: div\ncases: 2\nseed: 1\nvary:\n"
                                      "  duration: {values: [3]}\n"
                                      "  metrics.t_settle: {values: [1]}\n"
                                      "  observer.innovation: {values: [predecessor]}\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(run("sweep " + (dir / "spec.yaml").string() + " -q --out " + out.string()), 3);
  ASSERT_NE(slurp(out / "results.jsonl").find("\"status\":\"diverged\""), std::string::npos);
  ASSERT_EQ(run("sweep --report " + out.string()), 0);
  std::istringstream rows(slurp(out / "report_cases.dat"));
  int cases = 0;
  for (std::string line; std::getline(rows, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++cases;
    std::istringstream f(line);
    std::string index, n, s_sigma, s_D, ratio, error, interval, pareto;
    f >> index >> n >> s_sigma >> s_D >> ratio >> error >> interval >> pareto;
    EXPECT_EQ(error, "NaN") << line;
    EXPECT_EQ(pareto, "0") << line;
  }
  EXPECT_EQ(cases, 2);
}
