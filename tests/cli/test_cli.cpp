// End-to-end tests through the real `platoon` binary.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "cli_support.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/io/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using platoon_test::Result;
using platoon_test::run;
using platoon_test::scratch;
using platoon_test::slurp;

nlohmann::json summary(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

// Nothing named like the output directory may exist after a refused run (not even a temporary).
void expect_nothing_left(const fs::path& dir) {
  EXPECT_FALSE(fs::exists(dir)) << dir;
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().rfind(dir.filename().string() + ".partial", 0),
              std::string::npos)
        << e.path();
}

}  // namespace

TEST(Cli, RunLinearWritesOutputs) {
  const fs::path out = scratch("linear");
  const Result r = run("run linear --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"trajectories.csv", "events.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = summary(out);
  ASSERT_EQ(j["vehicles"].size(), 4u);
  for (const auto& v : j["vehicles"]) {
    const double ratio = v["triggering_ratio_percent"];
    EXPECT_GT(ratio, 0.0);
    EXPECT_LE(ratio, 100.0);
  }
  EXPECT_GT(j["min_pairwise_distance"].get<double>(), 5.0);
  EXPECT_NE(r.out.find("Triggering ratio %"), std::string::npos);
  EXPECT_NE(r.out.find("Reduction %"), std::string::npos);
}

// docs/model.md §10: the linear-queue followers reach the reference lane y = 5.4 (within 0.1 m) by
// t = 15 s, and the spacing stays above 5 m.
TEST(Cli, LinearQueueReachesLaneBy15s) {
  const fs::path out = scratch("queue");
  ASSERT_EQ(run("run linear-queue --quiet --out " + out.string()).code, 0);
  std::ifstream in(out / "trajectories.csv");
  std::string line;
  std::getline(in, line);
  int checked = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> c;
    while (std::getline(ss, cell, ',')) c.push_back(std::stod(cell));
    if (c[0] >= 15.0 && c[1] >= 2) {
      worst = std::max(worst, std::fabs(c[3] - 5.4));
      ++checked;
    }
  }
  EXPECT_GT(checked, 3 * 3000);
  EXPECT_LE(worst, 0.1);
  const auto j = summary(out);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_GT(j["vehicles"][i]["min_spacing"].get<double>(), 5.0);
  EXPECT_GT(j["min_pairwise_distance"].get<double>(), 5.0);
}

// Each kind of bad input: exit 2, a message naming the field, and no output left behind.
TEST(Cli, BadInputExitsTwoAndLeavesNothing) {
  struct Case {
    std::string yaml, expect;
  };
  const std::vector<Case> cases = {
      {"trigger:\n  s_sigmaa: 0.1\n", "did you mean 's_sigma'"},
      {"trigger: {s_sigma: [0.1\n", "malformed YAML"},
      {"topology:\n  kind: explicit\n  edges: [{from: 0, to: 1}, {from: 1, to: 2}, {from: 2, to: "
       "4}]\n",
       "AV3"},
      {"trigger: {s_sigma: 1.2}\n", "trigger.s_sigma: must be in (0, 1)"},
      {"trigger: {T_max: 0}\n", "trigger.T_max"},
      {"trigger: {T_max: -0.5}\n", "trigger.T_max"},
      {"observer: {L1: .inf}\n", "observer.L1: must be a finite number"},
      {"vehicles: [{mass: 1800, c_r: 0.01, cda: 0.7, p0: [0, 0], v0: [1, 0], p_hat0: [0, 0], "
       "v_hat0: [1, 0], delta: [.nan, 0]}]\n",
       "vehicles[0].delta[0]"},
      {"measurement: {T: abc}\n", "measurement.T: expected a number"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const fs::path file = scratch("bad" + std::to_string(k) + ".yaml");
    std::ofstream(file) << c.yaml;
    const fs::path out = scratch("bad_out" + std::to_string(k++));
    const Result r = run("run " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << c.yaml << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos)
        << "expected '" << c.expect << "' in: " << r.err;
    expect_nothing_left(out);
  }
  const fs::path out = scratch("bad_missing");
  Result r = run("run /no/such/file.yaml --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot open file"), std::string::npos) << r.err;
  expect_nothing_left(out);
  r = run("run linear --set trigger.s_sigma=0 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("trigger.s_sigma"), std::string::npos) << r.err;
  expect_nothing_left(out);
  EXPECT_EQ(run("frobnicate").code, 2);
  // --out naming an existing file, a policy name that does not exist, a negative speed.
  const fs::path file = scratch("plain_file");
  std::ofstream(file) << "x";
  r = run("run linear --set duration=1 --set metrics.t_settle=0 --out " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  r = run("run linear --compare periodic,sometimes --out " + scratch("c3").string());
  EXPECT_NE(r.err.find("--compare"), std::string::npos) << r.err;
  EXPECT_EQ(run("run linear --realtime -1").code, 2);
  // The real-time settings need --realtime and name their range.
  r = run("run linear --rt-priority 50");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--rt-priority requires --realtime"), std::string::npos) << r.err;
  r = run("run linear --realtime 1 --rt-priority 100");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--rt-priority"), std::string::npos) << r.err;
  r = run("run linear --realtime 1 --cpu 100000");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--cpu"), std::string::npos) << r.err;
  EXPECT_EQ(run("run linear --realtime 1 --spin-us -1").code, 2);
  EXPECT_EQ(run("verify --random 3 --vehicles 9..2").code, 2);
}

// A paced run writes realtime.json: every dispatched event in exactly one kind's lateness
// histogram, the settings echoed, and the fingerprint of the unpaced run (pacing only waits).
TEST(Cli, RealtimeRunWritesHistograms) {
  const fs::path out = scratch("realtime");
  const std::string args = "run linear --set duration=0.2 --set metrics.t_settle=0.1 --out ";
  const Result paced =
      run(args + out.string() + " --realtime 1 --spin-us 20 --mlock --rt-priority 10 --plot");
  ASSERT_EQ(paced.code, 0) << paced.err;
  const auto j = nlohmann::json::parse(std::ifstream(out / "realtime.json"));
  EXPECT_EQ(j["options"]["spin_us"].get<double>(), 20.0);
  std::uint64_t in_bins = 0;
  for (const auto& [kind, h] : j["histograms"]["lateness_by_kind"].items()) {
    for (const auto& b : h["bins"]) in_bins += b[1].get<std::uint64_t>();
    in_bins += h["overflow"].get<std::uint64_t>();
  }
  EXPECT_EQ(in_bins, j["lateness"]["count"].get<std::uint64_t>());
  EXPECT_GT(in_bins, 0u);
  // --plot draws the lateness histogram too (where gnuplot is installed, as install-deps does).
  if (platoon::io::gnuplot_available()) {
    EXPECT_TRUE(fs::exists(out / "fig_realtime_lateness.png"));
  }
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const fs::path off = scratch("realtime-off");
  const Result plain = run(args + off.string());
  ASSERT_EQ(plain.code, 0);
  const auto s2 = nlohmann::json::parse(std::ifstream(off / "summary.json"));
  EXPECT_EQ(summary["fingerprint"], s2["fingerprint"]);
  EXPECT_FALSE(fs::exists(off / "realtime.json"));
}

// show-config prints the effective scenario; feeding it back reproduces the run exactly.
TEST(Cli, ShowConfigRoundTripsFingerprint) {
  const Result show =
      run("show-config linear --set trigger.s_D=0.07 --set duration=10 --set metrics.t_settle=5");
  ASSERT_EQ(show.code, 0) << show.err;
  const fs::path file = scratch("effective.yaml");
  std::ofstream(file) << show.out;
  const fs::path a = scratch("fp_a"), b = scratch("fp_b");
  ASSERT_EQ(run("run linear --quiet --set trigger.s_D=0.07 --set duration=10 --set "
                "metrics.t_settle=5 --out " +
                a.string())
                .code,
            0);
  ASSERT_EQ(run("run " + file.string() + " --quiet --out " + b.string()).code, 0);
  EXPECT_EQ(summary(a)["fingerprint"], summary(b)["fingerprint"]);
  EXPECT_EQ(slurp(a / "events.csv"), slurp(b / "events.csv"));
}

TEST(Cli, CompareWritesOneRowPerPolicy) {
  const fs::path out = scratch("compare");
  const Result r =
      run("run linear --set duration=5 --set metrics.t_settle=2 --compare "
          "periodic,event,self,self+guard --out " +
          out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "compare.json"));
  ASSERT_EQ(j["policies"].size(), 4u);
  // periodic triggers at every sample: ratio exactly 100 %.
  EXPECT_DOUBLE_EQ(j["policies"][0]["triggering_ratio_percent"].get<double>(), 100.0);
  EXPECT_EQ(run("run linear --compare periodic,sometimes --out " + scratch("c2").string()).code, 2);
}

TEST(Cli, ScenariosListsBuiltins) {
  const Result r = run("scenarios");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("linear-queue"), std::string::npos);
}

// docs/scenario-format.md's table of declared parameters is what the declarations print: a
// parameter added, removed or changed in a plug-in and not in the docs (or the other way
// round) fails here.
// The block of docs/scenario-format.md between `<!-- platoon COMMAND: begin -->` and its end.
std::string generated_block(const std::string& command) {
  const std::string docs = slurp(fs::path(PLATOON_SOURCE_DIR) / "docs" / "scenario-format.md");
  const std::string begin = "<!-- platoon " + command + ": begin -->\n",
                    end = "<!-- platoon " + command + ": end -->";
  const auto b = docs.find(begin), e = docs.find(end);
  if (b == std::string::npos || e == std::string::npos) return "(no block for " + command + ")";
  return docs.substr(b + begin.size(), e - b - begin.size());
}

TEST(Cli, ParameterTableInTheDocsIsTheDeclared) {
  const Result r = run("parameters --markdown");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(generated_block("parameters --markdown"), r.out);
  // Each declared path is one row, and the plain listing names the same paths.
  const Result plain = run("parameters");
  ASSERT_EQ(plain.code, 0) << plain.err;
  for (const char* path :
       {"controller.K1", "controller.rbf.count", "observer.L2", "controller.cacc.h", "plant.tau"}) {
    EXPECT_NE(r.out.find(std::string("| `") + path + "` |"), std::string::npos) << path;
    EXPECT_EQ(plain.out.find(path) == std::string::npos, false) << path;
  }
}

// The fault table of docs/scenario-format.md is `platoon faults --markdown`: one row per
// registered model, and --json (what scripts/robustness.py reads) lists the same models, each
// with at least one row of the fault matrix.
TEST(Cli, FaultTableInTheDocsIsTheRegistered) {
  const Result r = run("faults --markdown");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(generated_block("faults --markdown"), r.out);
  const Result j = run("faults --json");
  ASSERT_EQ(j.code, 0) << j.err;
  const auto models = nlohmann::json::parse(j.out);
  ASSERT_EQ(models.size(), platoon::core::fault_models().all().size());
  for (const auto& m : models) {
    EXPECT_NE(r.out.find("| `" + m["name"].get<std::string>() + "` |"), std::string::npos);
    EXPECT_FALSE(m["robustness_cells"].empty()) << m["name"];
  }
}

// `verify --json DIR` gave exit 1 ("cannot rename: Is a directory") and left v.json.tmp-<pid>:
// it is bad input, exit 2 naming --json, and nothing is left beside it.
TEST(Cli, VerifyJsonIntoADirectoryIsBadInput) {
  const fs::path dir = scratch("verify_json_dir");
  fs::create_directories(dir / "v.json");
  const Result r = run("verify linear --set duration=1 --set metrics.t_settle=0.5 --json " +
                       (dir / "v.json").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename() != "v.json";
  EXPECT_EQ(entries, 0u);
  EXPECT_TRUE(fs::is_empty(dir / "v.json"));
}

// Under a file-size limit (ulimit -f) the process died of SIGXFSZ (exit 153, no message) and
// left DIR.partial-<pid>: the signal is ignored, the write's EFBIG is reported (exit 1, a
// message), and nothing is left.
TEST(Cli, FileSizeLimitIsAnErrorAndLeavesNothing) {
  const fs::path dir = scratch("fsize");
  fs::create_directories(dir);
  const std::string cmd = "ulimit -f 16; " + std::string(PLATOON_BINARY) +
                          " run linear --set duration=2 --set metrics.t_settle=1 -q --out " +
                          (dir / "limited").string() + " > /dev/null 2> " +
                          (dir / "err.txt").string();
  const int st = std::system(("sh -c '" + cmd + "'").c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 1);
  EXPECT_NE(slurp(dir / "err.txt").find("cannot write"), std::string::npos)
      << slurp(dir / "err.txt");
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find("limited"), std::string::npos) << e.path();
}

// A user's first hour (issue 27): `verify -q` prints only its last line; a mistyped option or
// subcommand gets a did-you-mean; `cacc-string-N` taken literally says what N is; an --out
// under /proc says why it cannot be written.
TEST(Cli, FirstHourMessages) {
  const fs::path json = scratch("quiet_verify") / "v.json";
  const Result q = run("verify -q --set duration=2 --json " + json.string());
  EXPECT_TRUE(q.code == 0 || q.code == 3) << q.err;
  EXPECT_EQ(std::count(q.out.begin(), q.out.end(), '\n'), 1) << q.out;
  EXPECT_NE(q.out.find("wrote " + json.string()), std::string::npos) << q.out;
  EXPECT_EQ(q.err, "");
  const Result sett = run("run --sett duration=1");
  EXPECT_EQ(sett.code, 2);
  EXPECT_NE(sett.err.find("'--sett': did you mean '--set'?"), std::string::npos) << sett.err;
  const Result rn = run("rn linear");
  EXPECT_EQ(rn.code, 2);
  EXPECT_NE(rn.err.find("'rn': did you mean 'run'?"), std::string::npos) << rn.err;
  const Result n = run("run cacc-string-N");
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("takes the vehicle count N as a number in [2, 1000]"), std::string::npos)
      << n.err;
  const Result proc = run("run --set duration=1 --out /proc/platoon-test");
  EXPECT_EQ(proc.code, 2);
  EXPECT_NE(proc.err.find("does not take new folders"), std::string::npos) << proc.err;
}

// The figures follow the data (issue 27): Fig. 2(c) starts at 0, so the minimum distance's line
// is inside the frame; Fig. 2(a)'s error axis is as large as the run's errors; a run without
// lateral motion (the CACC) gets no Fig. 2(b); Fig. 3 has a panel per vehicle with its minimum
// marked, and C1's bound where a verify.json of the same run is in the folder (not another's).
TEST(Cli, PlotsFollowTheData) {
  if (!platoon::io::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path cacc = scratch("plots-cacc");
  ASSERT_EQ(run("run cacc-string --set duration=20 --plot -q --out " + cacc.string()).code, 0);
  EXPECT_FALSE(fs::exists(cacc / "fig2b_lateral.png")) << "the CACC has no lateral motion";
  for (const char* f : {"fig2a_longitudinal.png", "fig2c_safe_distances.png", "fig3_intervals.png"})
    EXPECT_GT(fs::file_size(cacc / f), 10000u) << f;
  const std::string gp = slurp(cacc / "plots.gp");
  EXPECT_NE(gp.find("set yrange [0:*]"), std::string::npos);
  EXPECT_EQ(gp.find("set yrange [-1.5:1.5]"), std::string::npos);
  EXPECT_NE(gp.find("set yrange [-1.05 * error_max:1.05 * error_max]"), std::string::npos);
  EXPECT_NE(gp.find("set multiplot layout 8,1 title \"Fig. 3"), std::string::npos);
  EXPECT_NE(gp.find("with lines lt 8 title 'AV8 spacing error'"), std::string::npos);
  EXPECT_NE(gp.find("$min8 << EOD"), std::string::npos);
  EXPECT_EQ(gp.find("C1 bound"), std::string::npos) << "no verify.json: no bound drawn";

  const fs::path lin = scratch("plots-linear");
  const std::string args = "--set duration=3 --set metrics.t_settle=1 ";
  ASSERT_EQ(run("run linear " + args + "-q --out " + lin.string()).code, 0);
  // A verify.json of another run (another s_D) is not this run's: its bound is not drawn.
  ASSERT_EQ(run("verify linear " + args + "--set trigger.s_D=0.07 -q --json " +
                (lin / "verify.json").string())
                .code,
            3);
  ASSERT_EQ(run("plot " + lin.string()).code, 0);
  EXPECT_TRUE(fs::exists(lin / "fig2b_lateral.png"));
  EXPECT_EQ(slurp(lin / "plots.gp").find("C1 bound"), std::string::npos);
  ASSERT_EQ(run("verify linear " + args + "-q --json " + (lin / "verify.json").string()).code, 3);
  ASSERT_EQ(run("plot " + lin.string()).code, 0);
  const std::string gp2 = slurp(lin / "plots.gp");
  const auto verdicts = nlohmann::json::parse(slurp(lin / "verify.json"))["verdicts"];
  int bounds = 0;
  for (const auto& v : verdicts)
    if (v["claim"] == "C1") {
      ++bounds;
      EXPECT_NE(gp2.find(fmt::format("{:.9g} with lines dt 2 lw 2 lc 'red' title 'C1 bound",
                                     v["bound"].get<double>())),
                std::string::npos)
          << v["vehicle"];
    }
  EXPECT_EQ(bounds, 4);
  EXPECT_NE(gp2.find("set multiplot layout 4,1 title \"Fig. 3"), std::string::npos);
}

// What Fig. 3 reads from the folder is the user's: a verify.json whose C1 detail carries a quote
// and a backtick (gnuplot would run the backtick) is drawn with no label from it, mistyped
// fields mean no marks (not an internal error), and a vehicle that never triggered twice gets a
// panel saying so (gnuplot refuses an all-undefined plot, which took the whole run with it).
TEST(Cli, PlotsSurviveHostileAndEmptyInputs) {
  if (!platoon::io::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = scratch("plots-hostile");
  ASSERT_EQ(run("run linear --set duration=0.13 --set metrics.record_interval=0.001 --set "
                "metrics.t_settle=0 --set trigger.s_D=1000 --plot -q --out " +
                dir.string())
                .code,
            0);
  EXPECT_TRUE(fs::exists(dir / "fig3_intervals.png"));
  EXPECT_NE(slurp(dir / "plots.gp").find("AV2: no inter-event interval"), std::string::npos);
  const fs::path planted = dir / "PLANTED";
  nlohmann::json v = {{"fingerprint", summary(dir)["fingerprint"]},
                      {"verdicts",
                       {{{"claim", "C1"},
                         {"vehicle", "AV1"},
                         {"bound", 1e-5},
                         {"detail", "bound = x' `touch " + planted.string() + "` 'y; more"}}}}};
  std::ofstream(dir / "verify.json") << v.dump();
  ASSERT_EQ(run("plot " + dir.string()).code, 0);
  EXPECT_FALSE(fs::exists(planted)) << "gnuplot ran a command from verify.json";
  EXPECT_NE(slurp(dir / "plots.gp").find("title 'C1 bound (policy) 10 µs'"), std::string::npos);
  // Mistyped fields: no marks, figures still drawn.
  auto s = summary(dir);
  s["fingerprint"] = 5;
  s["vehicles"][0]["interval_min"] = "short";
  std::ofstream(dir / "summary.json") << s.dump();
  v["verdicts"] = "none";
  std::ofstream(dir / "verify.json") << v.dump();
  const Result r = run("plot " + dir.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "plots.gp").find("C1 bound"), std::string::npos);
}
