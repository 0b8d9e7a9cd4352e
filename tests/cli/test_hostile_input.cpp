// Hostile input through the real `platoon` binary (issue 11): bad input exits 2 naming what to
// change and leaves nothing; a diverging run stops with a diagnostic and exit 3; SIGINT/SIGTERM
// leave nothing; outputs are replaced whole; no input writes outside the output folder.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include "cli_support.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;

namespace {

using platoon_test::Result;
using platoon_test::run;
using platoon_test::scratch;
using platoon_test::slurp;

// Neither the folder nor a temporary sibling of it exists.
void expect_nothing_at(const fs::path& dir) {
  EXPECT_FALSE(fs::exists(dir)) << dir;
  if (!fs::exists(dir.parent_path())) return;
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().rfind(dir.filename().string() + ".", 0),
              std::string::npos)
        << e.path();
}

const char* kShort = "--set duration=1 --set metrics.t_settle=0.5";

}  // namespace

// Every class of bad input the issue found: exit 2, a message naming the field or option, and
// nothing written.
TEST(HostileInput, BadInputExitsTwoNamingTheField) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "multi.yaml") << "name: a\n---\nname: b\n";
  std::ofstream(dir / "escape.yaml") << "name: ../../escaped\n";
  std::ofstream(dir / "absolute.yaml") << "name: /tmp/escaped\n";
  const fs::path out = dir / "out";
  const struct {
    std::string args, names;
  } cases[] = {
      {"run linear --set name.x=1", "--set: 'name' is a value"},
      {"run linear --set vehicles.1abc.mass=1", "index it with a number"},
      {"run linear --set vehicles[0.mass=1", "'[' without ']'"},
      {"run linear --set trigger..s_D=1", "malformed key path"},
      {"verify --random 1 --vehicles 2abc", "--vehicles"},
      {"verify --random 0", "--random"},
      {"run " + dir.string(), "is a directory"},
      {"run /dev/zero", "not a regular file"},
      {"run " + (dir / "multi.yaml").string(), "a second YAML document starts here"},
      // A stray ',' made yaml-cpp's LoadAll allocate without end (found by fuzz_scenario).
      {"run " + std::string(PLATOON_SOURCE_DIR) + "/fuzz/regressions/scenario/stray-comma.yaml",
       "a stray ','"},
      {"run " + (dir / "escape.yaml").string(), "name: must be"},
      {"run " + (dir / "absolute.yaml").string(), "name: must be"},
      {"run linear --set integrator.kind=cvod", "did you mean 'cvode'"},
      {"run linear --set trigger.policy=selff", "did you mean 'self'"},
      {"run linear --set integrator.h_max=1e-9", "integrator.h_max"},
      {"run linear --set integrator.atol=5e-324", "integrator.atol"},
      {"run linear --set trigger.T_max=1e-12", "trigger.T_max"},
      {"run linear --set trigger.T_p=1e-9", "trigger.T_p"},
      // Controller and plant constants (docs/model.md §13).
      {"run cacc-string --set plant.tau=0", "plant.tau: must be in [0.0001, 10]"},
      {"run cacc-string --set plant.tau=-1", "plant.tau"},
      {"run cacc-string --set controller.cacc.h=-0.1", "controller.cacc.h: must be in [0, 100]"},
      {"run cacc-string --set controller.cacc.k_p=0", "controller.cacc.k_p: must be in (0, 1000]"},
      {"run cacc-string --set controller.cacc.k_p=-2", "controller.cacc.k_p"},
      {"run cacc-string --set controller.family=cac", "did you mean 'cacc'"},
      {"run cacc-string --set plant.kind=linear-lagg", "did you mean 'linear-lag'"},
      {"run cacc-string --set plant.kind=point-mass", "needs a plant with an acceleration state"},
      {"run linear --set plant.kind=linear-lag", "needs a plant of 2 states per axis"},
      {"run cacc-string --set topology.kind=bidirectional --set controller.cacc.k_d=0.01",
       "controller.cacc.k_d: must exceed plant.tau * k_p"},
      {"run cacc-string-1", "N must be in [2, 1000]"},
      {"run cacc-string-x", "cacc-string-<N> takes the vehicle count N"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args + " " + kShort + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
    expect_nothing_at(out);
  }
  // The escaping names wrote nothing outside out/ either.
  EXPECT_FALSE(fs::exists("/tmp/escaped"));
  EXPECT_FALSE(fs::exists(dir.parent_path().parent_path() / "escaped"));
}

// The rest of issue 28's reproducers (items 7 and 14): each exits 2 naming the option or field,
// promptly (a random topology of 10,001 vehicles was refused only after 2 minutes and 1.3 GB,
// once it had been drawn), and writes nothing.
TEST(HostileInput, LateAndLaxRefusals) {
  const fs::path dir = scratch("late");
  fs::create_directories(dir);
  const auto aliases = [&](const std::string& name, int n, const std::string& topology) {
    std::ofstream f(dir / name);
    f << "base: linear\ntopology: " << topology << "\nvehicles:\n  - &v {mass: 1800, "
      << "mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [0, 0], v0: [15, 0], p_hat0: [0, 0], "
      << "v_hat0: [15, 0], delta: [0, 0]}\n";
    for (int i = 1; i < n; ++i) f << "  - *v\n";
  };
  aliases("random10001.yaml", 10001, "{kind: random}");
  aliases("dense3000.yaml", 3000, "{kind: random}");
  {
    std::ofstream f(dir / "deep.yaml");
    f << "duration: 1\nx: " << std::string(1000, '[') << std::string(1000, ']') << "\n";
  }
  const std::string out_ = " --out " + (dir / "out").string(), short_ = std::string(" ") + kShort;
  const fs::path out = dir / "out";
  const struct {
    std::string args, names;
  } cases[] = {
      {"run " + (dir / "random10001.yaml").string() + out_, "at most 10000 vehicles, got 10001"},
      {"run " + (dir / "dense3000.yaml").string() + out_,
       "topology.random.extra_edge_probability: 0.2 draws N(N-1)p = 1799400 edges"},
      {"run " + (dir / "deep.yaml").string() + out_, "levels deep"},
      {"run linear --realtime nan" + short_ + out_,
       "--realtime: must be a finite number in (0, 1e6], got 'nan'"},
      {"run linear --realtime inf" + short_ + out_,
       "--realtime: must be a finite number in (0, 1e6]"},
      {"run linear --out ''", "--out: must be a path"},
      {"verify linear --json ''", "--json: must be a path"},
      {"verify --random 2 --seed -1" + out_, "--seed: must be a whole number in [0, 2^64 - 1]"},
      {"verify --random 2 --seed 1e3" + out_, "--seed: must be a whole number"},
      {"run linear --realtime 1 --spin-us nan" + short_ + out_,
       "--spin-us: must be a finite number"},
      {"run linear --realtime 1e300" + short_ + out_,
       "--realtime: must be a finite number in (0, 1e6]"},
      {"verify cacc-string --omegas nan", "--omegas: must be a finite number"},
      {"sweep x.yaml --case 18446744073709551615",
       "--case: must be a whole number in [0, 2^63 - 1]"},
      {"sweep " + std::string(PLATOON_SOURCE_DIR) + "/examples/sweeps/throughput.yaml --case -1",
       "--case: must be a whole number in [0, 2^63 - 1], got '-1'"},
      {"sweep --report ''", "--report: must be a path"},
      // Item 8: admitted, but an hour's work: the estimate, and --yes to run it anyway.
      {"run linear --set duration=1e6" + out_,
       "--yes: this is estimated at 4e+09 vehicle-samples and 4e+09 link-samples"},
      {"run linear --set measurement.T=1e-5 --set controller.udot_step=1e-6 "
       "--set integrator.h_max=1e-5 --set duration=10000" +
           out_,
       "pass --yes to run it"},
      {"verify --random 100000 --vehicles 12..12 --duration 100 -j 1" + out_, "(100000 runs)"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
    expect_nothing_at(out);
  }
}

// An output folder that is not platoon's is never replaced, and an unwritable one is bad input.
TEST(HostileInput, OutputFolderRefusals) {
  const fs::path mine = scratch("not_ours");
  fs::create_directories(mine);
  std::ofstream(mine / "thesis.tex") << "precious";
  Result r = run(std::string("run linear ") + kShort + " --out " + mine.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("not a platoon output folder"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(mine / "thesis.tex"), "precious");
  r = run(std::string("run linear ") + kShort + " --out /proc/platoon-test");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

// `--out X/` is `--out X`; a second run replaces X whole: the first run's figures do not stay
// beside the second run's data.
TEST(HostileInput, OutputReplacedWholeAndTrailingSlash) {
  const fs::path dir = scratch("whole");
  Result r = run(std::string("run linear ") + kShort + " --plot -q --out " + dir.string() + "/");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  for (const auto& e : fs::directory_iterator(dir))  // the temporary folder was beside, not in
    EXPECT_FALSE(fs::is_directory(e.path())) << e.path();
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(dir)) pngs += e.path().extension() == ".png";
  if (pngs == 0) GTEST_SKIP() << "gnuplot is not installed: no figures to be left behind";
  r = run(std::string("run linear ") + kShort + " -q --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".png") << "stale figure " << e.path();
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

// A temporary folder left by a process that no longer exists (kill -9) is removed by the next
// run into the same folder; one whose process is alive (this test) is left alone.
TEST(HostileInput, StalePartialsOfDeadProcessesRemoved) {
  const fs::path dir = scratch("stale");
  const fs::path dead = dir.string() + ".partial-999999999",
                 alive = dir.string() + ".partial-" + std::to_string(::getpid());
  fs::create_directories(dead);
  fs::create_directories(alive);
  const Result r = run(std::string("run linear ") + kShort + " -q --out " + dir.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  fs::remove_all(alive);
}

// Values inside the old ranges that made the run silently NaN: now it stops where it diverges,
// exits 3, keeps its outputs labelled "diverged", and no NaN becomes a number in summary.json.
TEST(HostileInput, DivergenceIsDiagnosedNeverSilentNaN) {
  for (const std::string set : {"plant.k_y=1e7", "vehicles[1].mass=1", "observer.L1=1e6"}) {
    const fs::path dir = scratch("diverge");
    const Result r = run("run linear --set " + set + " -q --out " + dir.string());
    EXPECT_EQ(r.code, 3) << set << "\n" << r.err;
    EXPECT_NE(r.err.find("DIVERGED"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
    EXPECT_EQ(j["status"], "diverged") << set;
    EXPECT_LT(j["end_time"].get<double>(), 50.0);
    EXPECT_EQ(j["divergence"]["vehicle"].get<std::string>().rfind("AV", 0), 0u);
    for (const auto& v : j["vehicles"])
      for (const char* k : {"rms_long_error", "max_long_error", "max_observer_error"})
        EXPECT_TRUE(v[k].is_number() && std::isfinite(v[k].get<double>())) << set << " " << k;
    const std::string traj = slurp(dir / "trajectories.csv");
    EXPECT_EQ(traj.find("nan"), std::string::npos) << set;
    const Result v = run("verify linear --set " + set + " --json " + (dir / "v.json").string());
    EXPECT_EQ(v.code, 3) << v.err;
    const auto vj = nlohmann::json::parse(slurp(dir / "v.json"));
    for (const auto& verdict : vj["verdicts"]) {
      EXPECT_FALSE(verdict["pass"].get<bool>());
      EXPECT_EQ(verdict["quantity"], "not checked: the run diverged");
    }
  }
}

// Triggers a nanosecond apart (s_D, s_sigma at the smallest double) are refused within seconds
// instead of running for days.
TEST(HostileInput, EventBudgetRefusesRunawayTriggering) {
  const fs::path dir = scratch("budget");
  const Result r =
      run("run linear --set trigger.s_D=5e-324 --set trigger.s_sigma=5e-324 --out " + dir.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("trigger: the run dispatched"), std::string::npos) << r.err;
  expect_nothing_at(dir);
}

// SIGINT and SIGTERM stop a long run cleanly: exit 130 / 143, a message, and neither the folder
// nor its temporary sibling is left.
TEST(HostileInput, InterruptLeavesNothing) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = scratch("interrupt");
    const std::string out = dir.string();
    // An hour's run (the work estimate asks for --yes; with it, the run starts).
    const char* argv[] = {PLATOON_BINARY, "run", "linear", "--set",     "duration=1000000",
                          "--yes",        "-q",  "--out",  out.c_str(), nullptr};
    pid_t pid = 0;
    ASSERT_EQ(
        posix_spawn(&pid, PLATOON_BINARY, nullptr, nullptr, const_cast<char**>(argv), environ), 0);
    // Wait until the run has created its temporary folder, then interrupt it.
    const fs::path partial = out + ".partial-" + std::to_string(pid);
    for (int k = 0; k < 200 && !fs::exists(partial); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ASSERT_EQ(::kill(pid, sig), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    expect_nothing_at(dir);
  }
}

// PLATOON_ISA (core/isa.hpp) is an option too: a value other than sse2 or auto is refused with
// exit 2 naming it; sse2 runs, with the fingerprint of the default path.
TEST(HostileInput, IsaSettingValidated) {
  const fs::path forced_dir = scratch("isa_sse2"), auto_dir = scratch("isa_auto");
  const auto fingerprint = [](const fs::path& dir) {
    const std::string s = slurp(dir / "summary.json");
    const std::size_t at = s.find("\"fingerprint\"");
    return at == std::string::npos ? std::string() : s.substr(at, 40);
  };
  ::setenv("PLATOON_ISA", "avx9", 1);
  const Result bad = run("scenarios");
  ::setenv("PLATOON_ISA", "sse2", 1);
  const Result forced =
      run(std::string("run linear ") + kShort + " -q --out " + forced_dir.string());
  ::unsetenv("PLATOON_ISA");
  const Result automatic =
      run(std::string("run linear ") + kShort + " -q --out " + auto_dir.string());
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("PLATOON_ISA"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("avx9"), std::string::npos) << bad.err;
  ASSERT_EQ(forced.code, 0) << forced.err;
  ASSERT_EQ(automatic.code, 0) << automatic.err;
  EXPECT_FALSE(fingerprint(forced_dir).empty());
  EXPECT_EQ(fingerprint(forced_dir), fingerprint(auto_dir));
}
