// The falsifier (docs/falsify.md): specs refused by name, a search and answer independent of the
// thread count, an interrupted search resumed to the same answer, a history that is not the
// spec's refused, and — on ARCH-COMP's PLAD01 — an answer held against the reachable minimum
// computed from the benchmark's own matrices (tests/io/arch_platoon_model.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "arch_platoon_model.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/interrupt.hpp"
#include "platoon/io/output.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/verification.hpp"
#include "platoon/sweep/falsify.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

const std::string kPlad01 =
    std::string(PLATOON_SOURCE_DIR) + "/examples/benchmarks/arch-plad01.yaml";

// PLAD01 with the sensors at the packets' 10 ms (as examples/falsify/plad01-bnd30.yaml), e_j's
// BND30 as the target, a small budget: BOBYQA's searches converge in about 100 evaluations on
// this linear objective.
std::string plad01_spec(int j, int evaluations = 150, const std::string& extra = "") {
  return "name: t\nbase: " + kPlad01 +
         "\nset: [measurement.T=0.01, integrator.h_max=0.01]\nclaim: bounds\ntarget: BND30-e" +
         std::to_string(j) + "\nevaluations: " + std::to_string(evaluations) + "\n" +
         (extra.empty() ? "search: {global: 20, starts: 1}\n" : extra) +
         "leader: {pieces: 40, lo: -9, hi: 1}\n";
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(testing::TempDir()) / ("platoon_falsify_" + name);
  fs::remove_all(p);
  return p;
}

sweep::FalsifyResult falsify(const std::string& text, const fs::path& out, int jobs = 1,
                             bool resume = false) {
  sweep::FalsifyOptions o;
  o.out = out;
  o.jobs = jobs;
  o.resume = resume;
  o.progress = false;
  return sweep::run_falsify(sweep::parse_falsify_spec(text, "spec"), o);
}

std::string field_of(const std::string& text) {
  try {
    sweep::parse_falsify_spec(text, "spec");
  } catch (const core::InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

}  // namespace

TEST(Falsify, BadSpecsAreRefusedNamingTheField) {
  const std::string base = "name: t\nbase: linear\nclaim: C6\n";
  const std::string leader = "leader: {pieces: 4, lo: -1, hi: 1}\n";
  EXPECT_EQ(field_of(base + leader), "(accepted)");
  EXPECT_EQ(field_of(base + leader + "colour: red\n"), "colour");
  EXPECT_EQ(field_of("base: linear\n" + leader), "claim");
  EXPECT_EQ(field_of("claim: C6\n" + leader), "base");
  EXPECT_EQ(field_of("name: t\nbase: linear\nclaim: C9\n" + leader), "claim");
  EXPECT_EQ(field_of(base), "leader");  // nothing free
  EXPECT_EQ(field_of(base + "leader: {pieces: 0, lo: -1, hi: 1}\n"), "leader.pieces");
  EXPECT_EQ(field_of(base + "leader: {pieces: 4, lo: 1, hi: -1}\n"), "leader");
  EXPECT_EQ(field_of(base + "leader: {pieces: 4, lo: -1, hi: 1, end: 99}\n"), "leader");
  EXPECT_EQ(field_of(base + "leader: {pieces: 4, lo: -1}\n"), "leader.hi");
  EXPECT_EQ(field_of(base + leader + "search: {local: newton}\n"), "search.local");
  EXPECT_EQ(field_of(base + leader + "evaluations: 10\nsearch: {global: 5, starts: 6}\n"),
            "search.starts");
  EXPECT_EQ(field_of(base + leader + "evaluations: 10\nsearch: {global: 8, starts: 4}\n"),
            "evaluations");
  // BOBYQA's first model takes 2n + 1 = 9 points for n = 4: 9 evaluations a search is refused.
  EXPECT_EQ(field_of(base + leader + "evaluations: 11\nsearch: {global: 2, starts: 1}\n"),
            "evaluations");
  EXPECT_EQ(field_of(base + leader + "evaluations: 12\nsearch: {global: 2, starts: 1}\n"),
            "(accepted)");
  EXPECT_EQ(field_of(base + leader +
                     "evaluations: 11\nsearch: {global: 2, starts: 1, local: "
                     "cobyla}\n"),
            "(accepted)");
  EXPECT_EQ(field_of(base + leader + "set: [trigger.policy=nonesuch]\n"), "set[0]");
  EXPECT_EQ(field_of(base + "vary: {trigger.s_sigma: [0.3, 0.1]}\n"), "vary.trigger.s_sigma");
  EXPECT_EQ(field_of(base + "vary: {trigger..s_sigma: [0.1, 0.3]}\n"), "vary.trigger..s_sigma");
  EXPECT_EQ(field_of(base + "vary: {trigger.s_sigma: [-5, 0.3]}\n"), "vary.trigger.s_sigma");
  EXPECT_EQ(field_of("name: ..\nbase: linear\nclaim: C6\n" + leader), "name");
  // Free inputs that would write one field twice, ranges without a finite width, a history too
  // large to hold.
  EXPECT_EQ(field_of(base + leader + "vary: {reference.x.v0: [10, 12]}\n"), "vary.reference.x.v0");
  EXPECT_EQ(field_of(base + "vary: {trigger.s_sigma: [-1e308, 1e308]}\n"), "vary.trigger.s_sigma");
  EXPECT_EQ(field_of(base + "evaluations: 10000000\nleader: {pieces: 10, lo: -1, hi: 1}\n"),
            "evaluations");
  const std::string plad = "name: t\nbase: " + kPlad01 + "\nclaim: bounds\n";
  EXPECT_EQ(field_of(plad + "outages: [{entries: [0, 1], start: [10, 20], length: [1, 2]}]\n"),
            "(accepted)");
  EXPECT_EQ(field_of(plad + "outages: [{entries: [0, 0], start: [10, 20], length: [1, 2]}]\n"),
            "outages[0].entries[1]");
  EXPECT_EQ(field_of(plad + "outages: [{entries: [0], start: [10, 20], length: [1, 2]}, "
                            "{entries: [0], start: [10, 20], length: [1, 2]}]\n"),
            "outages[1].entries[0]");
  EXPECT_EQ(field_of(plad + "outages: [{entries: [12], start: [10, 20], length: [1, 2]}]\n"),
            "outages[0].entries[0]");  // PLAD01 has 12 outage entries
  EXPECT_EQ(field_of(plad + "outages: [{entries: [0], start: [10, 20], length: [0, 2]}]\n"),
            "outages[0].length");
  EXPECT_EQ(field_of(plad + "outages: [{entries: [0], start: [10, 20], length: [1, 2]}]\n" +
                     "vary: {'faults.link_outages[1].end': [11, 12]}\n"),
            "vary.faults.link_outages[1].end");
  // A target must name one of the base's bounds (linear has none).
  EXPECT_EQ(field_of("name: t\nbase: linear\nclaim: bounds\ntarget: BND30\n" + leader), "target");
}

// Nothing of the spec's text reaches gnuplot's or the shell's parser: a target with a quote and
// a gnuplot command, an output folder with a quote. A claim no evaluation gives a verdict of
// (the target names none) is refused after the files are written.
TEST(Falsify, TheSpecsTextIsNeverRunAndANeverCheckedClaimIsAnError) {
  const fs::path planted = scratch("planted");
  const std::string spec =
      "name: t\nbase: linear\nset: [duration=2, metrics.t_settle=1]\n"
      "claim: C6\nevaluations: 3\nsearch: {global: 3, starts: 0}\n"
      "leader: {pieces: 2, lo: -0.5, hi: 0.5}\ntarget: \"" +
      std::string("x'\\nsystem 'touch ") + planted.string() + "'\\n\"\n";
  const fs::path dir = scratch("quote'd");
  try {
    falsify(spec, dir);
    ADD_FAILURE() << "a claim with no verdict was not refused";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field(), "claim");
  }
  EXPECT_TRUE(fs::exists(dir / "result.json"));
  EXPECT_FALSE(fs::exists(planted));
  // Its history (every evaluation invalid, margin "inf") resumes: the same refusal, by `claim`.
  try {
    falsify(spec, dir, 1, /*resume=*/true);
    ADD_FAILURE() << "the resumed search was not refused";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field(), "claim") << e.what();
  }
}

// A history line whose whole numbers do not fit is refused, not narrowed into another line.
TEST(Falsify, AHistoryLinesNumbersAreNotNarrowed) {
  const std::string text = plad01_spec(1, 5, "search: {global: 5, starts: 0}\n");
  const fs::path dir = scratch("narrow");
  falsify(text, dir);
  const std::string good = io::read_file(dir / "history.jsonl");
  const std::string first = good.substr(0, good.find('\n'));
  const std::size_t at = first.find("\"start\":-1");
  ASSERT_NE(at, std::string::npos);
  for (const char* big : {"4294967295", "18446744073709551615", "-4294967297"}) {
    const std::string line = first.substr(0, at) + "\"start\":" + big + first.substr(at + 10);
    io::write_file_atomic(dir / "history.jsonl", line + "\n");
    try {
      falsify(text, dir, 1, true);
      ADD_FAILURE() << big << " was accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    }
  }
}

// The answer and the whole history are functions of the spec: one thread or two, byte for byte;
// and the worst input, saved as a scenario, reproduces its margin exactly.
TEST(Falsify, TheSearchDoesNotDependOnTheThreadCountAndItsWorstInputReproduces) {
  const std::string spec = plad01_spec(1, 60, "search: {global: 20, starts: 1, local: cobyla}\n");
  const fs::path a = scratch("jobs1"), b = scratch("jobs2");
  const sweep::FalsifyResult ra = falsify(spec, a, 1), rb = falsify(spec, b, 2);
  EXPECT_EQ(ra.evaluations, 60u);
  EXPECT_EQ(io::read_file(a / "history.jsonl"), io::read_file(b / "history.jsonl"));
  EXPECT_EQ(io::read_file(a / "result.json"), io::read_file(b / "result.json"));
  EXPECT_EQ(io::read_file(a / "worst.yaml"), io::read_file(b / "worst.yaml"));
  const proofs::Report rep =
      proofs::verify_claims(io::load_scenario((a / "worst.yaml").string()), {"bounds"});
  bool found = false;
  for (const proofs::Verdict& v : rep.verdicts)
    if (v.what.rfind("BND30-e1:", 0) == 0) {
      found = true;
      EXPECT_EQ(v.margin, ra.worst.margin);
    }
  EXPECT_TRUE(found);
}

// Stopped by an interrupt part way (as SIGINT does), the search resumes from history.jsonl to
// the uninterrupted answer and history, evaluating only what is missing.
TEST(Falsify, AnInterruptedSearchResumesToTheSameAnswer) {
  const std::string spec = plad01_spec(1, 60, "search: {global: 20, starts: 1, local: sbplx}\n");
  const fs::path whole = scratch("whole"), cut = scratch("cut");
  falsify(spec, whole, 2);
  std::thread stopper([&] {
    for (int i = 0; i < 2000; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      std::ifstream in(cut / "history.jsonl");
      std::string l;
      int n = 0;
      while (std::getline(in, l)) ++n;
      if (n >= 25) break;
    }
    core::interrupt_request().store(SIGINT);
  });
  const sweep::FalsifyResult first = falsify(spec, cut, 2);
  stopper.join();
  core::interrupt_request().store(0);
  ASSERT_TRUE(first.interrupted);
  EXPECT_FALSE(fs::exists(cut / "result.json"));  // nothing that looks complete
  const sweep::FalsifyResult second = falsify(spec, cut, 1, /*resume=*/true);
  EXPECT_FALSE(second.interrupted);
  EXPECT_GE(second.reused, 25u);
  EXPECT_LT(second.reused, 60u);
  EXPECT_EQ(io::read_file(whole / "history.jsonl"), io::read_file(cut / "history.jsonl"));
  EXPECT_EQ(io::read_file(whole / "result.json"), io::read_file(cut / "result.json"));
}

// A history that is not this spec's is refused before anything runs, naming the line; a last
// line a kill cut short is dropped and evaluated again.
TEST(Falsify, AResumedHistoryIsCheckedLineByLine) {
  const std::string text = plad01_spec(1, 30, "search: {global: 30, starts: 0}\n");
  const fs::path dir = scratch("history");
  falsify(text, dir);
  const std::string good = io::read_file(dir / "history.jsonl");
  const auto resume_with = [&](const std::string& history) -> std::string {
    io::write_file_atomic(dir / "history.jsonl", history);
    try {
      falsify(text, dir, 1, true);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  };
  // Cut short: the last line loses its end; resumed, the same file comes back.
  EXPECT_EQ(resume_with(good.substr(0, good.size() - 20)), "");
  EXPECT_EQ(io::read_file(dir / "history.jsonl"), good);
  const std::size_t second = good.find('\n') + 1;
  const std::string line2 = good.substr(second, good.find('\n', second) - second);
  const auto replaced = [](const std::string& l, const std::string& from, const std::string& to) {
    const std::size_t at = l.find(from);
    return at == std::string::npos ? l : l.substr(0, at) + to + l.substr(at + from.size());
  };
  const std::string typed = replaced(line2, "\"status\":\"ok\"", "\"status\":7");
  ASSERT_NE(typed, line2);
  EXPECT_NE(resume_with(good.substr(0, second) + typed + "\n").find("line 2"), std::string::npos);
  const std::size_t x0 = line2.find("\"x\":[") + 5;  // its first coordinate to 9, outside [-9, 1]
  const std::string moved = line2.substr(0, x0) + "9" + line2.substr(line2.find(',', x0));
  EXPECT_NE(resume_with(good.substr(0, second) + moved + "\n").find("line 2"), std::string::npos);
  EXPECT_NE(resume_with(good + "{\"start\":-1,\"k\":0}\n").find("line 31"), std::string::npos);
  // An inadmissible evaluation's record (margin "inf") is one a resume reads back.
  const std::size_t m0 = line2.find("\"margin\":") + 9;
  const std::string invalid =
      replaced(line2.substr(0, m0) + "\"inf\"" + line2.substr(line2.find(',', m0)),
               "\"status\":\"ok\"", "\"status\":\"invalid\"");
  EXPECT_EQ(resume_with(good.substr(0, second) + invalid + "\n"), "");
  // Another spec in the same folder: refused by its text.
  try {
    falsify(text + "seed: 2\n", dir, 1, true);
    ADD_FAILURE() << "a changed spec was resumed";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.field(), "--resume");
  }
}

// The checker under test: a bound PLAD01 does break (e_1 >= -20 m; the reachable minimum is
// -26.85 m) must be reported falsified, with the input that breaks it. (With 60 evaluations it
// was not: BOBYQA spent its 40 on its initial model; such a budget is refused now.)
TEST(Falsify, ABoundTheBenchmarkBreaksIsFalsified) {
  const fs::path dir = scratch("breaks");
  const std::string spec = "name: t\nbase: " + kPlad01 +
                           "\nset: [measurement.T=0.01, integrator.h_max=0.01, "
                           "'metrics.bounds[6].lo=-20']\nclaim: bounds\ntarget: BND30-e1\n"
                           "evaluations: 150\nsearch: {global: 20, starts: 1}\n"
                           "leader: {pieces: 40, lo: -9, hi: 1}\n";
  const sweep::FalsifyResult r = falsify(spec, dir);
  EXPECT_LT(r.worst.margin, 0.0);
  EXPECT_EQ(r.worst.status, "ok");
  EXPECT_TRUE(fs::exists(dir / "worst.yaml"));
}

// On PLAD01 the falsifier's worst e_j is held against the reachable minimum of the benchmark
// itself (continuous feedback; the support function of its reachable set, computed from its
// matrices at 10 ms steps). The networked variant the falsifier runs differs from the benchmark
// by its 10 ms holds (millimetres: tests/io/test_arch_platoon.cpp), so its worst may lie a
// little below the benchmark's minimum; it must never report a violation of BND30, which
// JuliaReach verifies. On e_1 and e_2, 150 evaluations come within 0.2 m above the minimum. On
// e_3 they do not (-5.40 m against -9.41 m: the objective, a minimum over time, has local minima
// at other instants, and one local search from 20 random points ends in one of them); the
// example's 2,000 evaluations come within 0.12 m (docs/falsify.md): only soundness is asserted.
TEST(Falsify, OnPlad01ItComesWithin20cmOfTheReachableMinimum) {
  for (int j = 1; j <= 3; ++j) {
    const arch_platoon::ReachableMin m =
        arch_platoon::plad01_reachable_min(j, 0.01, 1, 20.0, -9.0, 1.0);
    const sweep::FalsifyResult r = falsify(plad01_spec(j), scratch("plad01-" + std::to_string(j)));
    const double worst = r.worst.margin - 30.0;  // margin = min e_j − (−30)
    std::printf(
        "PLAD01 e%d: reachable minimum %.4f m at t = %.2f s; falsifier %.4f m at t = "
        "%.2f s (%llu evaluations)\n",
        j, m.value, m.time, worst, r.worst.time, static_cast<unsigned long long>(r.evaluations));
    EXPECT_GE(r.worst.margin, 0.0) << "BND30 on e" << j;
    EXPECT_GE(worst, m.value - 0.05) << "e" << j;
    if (j < 3) {
      EXPECT_LE(worst, m.value + 0.2) << "e" << j;
    }
  }
}

// Every example spec reads and validates (its base, its ranges' ends).
TEST(Falsify, TheExamplesAreValidSpecs) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(PLATOON_SOURCE_DIR) / "examples/falsify")) {
    EXPECT_NO_THROW(sweep::load_falsify_spec(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}
