// `platoon certify` end to end (docs/certification.md): ARCH-COMP PLAD01's specifications
// certified from the example spec, its exit codes (0 all certified, 3 one is not, 2 a bad spec
// naming the field) and certify.json.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using namespace platoon_test;

namespace {

// The example with its bounds replaced by `bounds` (YAML list) and its step by `step`.
fs::path variant(const std::string& name, const std::string& bounds, const std::string& step) {
  const std::string text =
      slurp(fs::path(PLATOON_SOURCE_DIR) / "examples/certify/arch-plad01.yaml");
  const std::string kept = text.substr(0, text.find("bounds:"));
  const fs::path dir = scratch("certify_" + name);
  fs::create_directories(dir);
  std::string body = kept;
  const std::size_t at = body.find("step: 0.02");
  body.replace(at, 10, "step: " + step);
  std::ofstream(dir / "spec.yaml") << body << "bounds:\n" << bounds;
  return dir / "spec.yaml";
}

}  // namespace

TEST(CertifyCli, Plad01IsCertifiedAndSaysSo) {
  const fs::path json = scratch("certify_plad01") / "certify.json";
  fs::create_directories(json.parent_path());
  const Result r = run("certify " + std::string(PLATOON_SOURCE_DIR) +
                       "/examples/certify/arch-plad01.yaml --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("9 of 9 bounds certified"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["bounds"].size(), 9u);
  for (const auto& b : j["bounds"]) {
    EXPECT_EQ(b["verdict"], "certified") << b["name"];
    EXPECT_LE(b["certified_lo"].get<double>(), b["attained_lo"].get<double>()) << b["name"];
    EXPECT_GE(b["certified_lo"].get<double>(), b["lo"].get<double>()) << b["name"];
  }
}

TEST(CertifyCli, ABoundSomeInputBreaksIsFalsifiedAndExitsThree) {
  // e_1 >= -20: the leader's braking drives it to -26.8 m. Coarse steps: a quick run.
  const Result r =
      run("certify " +
          variant("falsified", "  - {name: e1, c: [1, 0, 0, 0, 0, 0, 0, 0, 0], lo: -20}\n", "0.05")
              .string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.out.find("falsified"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 of 1 bounds certified"), std::string::npos) << r.out;
}

TEST(CertifyCli, BadSpecsExitTwoNamingTheField) {
  struct Case {
    std::string bounds, step, field;
  };
  const std::vector<Case> cases = {
      {"  - {name: e1, c: [1, 0, 0], lo: -20}\n", "0.05", "bounds[0].c"},
      {"  - {name: e1, c: [1, 0, 0, 0, 0, 0, 0, 0, 0], lo: .nan}\n", "0.05", "bounds[0].lo"},
      {"  - {name: e1, c: [1, 0, 0, 0, 0, 0, 0, 0, 0], lo: -20}\n", "0.03", "step"},
      {"  - {name: e1, c: [1, 0, 0, 0, 0, 0, 0, 0, 0], low: -20}\n", "0.05", "bounds[0].low"},
      {"  - {name: e1, c: [1, 0, 0, 0, 0, 0, 0, 0, 0], lo: -20}\n", "0.08", "schedule[1].start"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const Result r =
        run("certify " + variant("bad" + std::to_string(k++), c.bounds, c.step).string());
    EXPECT_EQ(r.code, 2) << c.field << ": " << r.err;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << r.err;
  }
  // An unbounded input cannot be certified: refused, naming it.
  const fs::path dir = scratch("certify_unbounded");
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml")
      << "name: u\nduration: 1\nstep: 0.1\nmodes: {m: {A: [[-1]], B: [[1]]}}\n"
         "input: {lo: -.inf, hi: 1}\nbounds: [{name: x, c: [1], hi: 1}]\n";
  const Result u = run("certify " + (dir / "spec.yaml").string());
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.err.find("input.lo"), std::string::npos) << u.err;
  // A mode defined twice is refused, not the second silently dropped.
  std::ofstream(dir / "dup.yaml") << "name: u\nduration: 1\nstep: 0.1\nmodes: {m: {A: [[-1]], B: "
                                     "[[1]]}, m: {A: [[1]], B: [[1]]}}\ninput: {lo: -1, hi: 1}\n"
                                     "bounds: [{name: x, c: [1], hi: 1}]\n";
  const Result d = run("certify " + (dir / "dup.yaml").string());
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find("modes.m"), std::string::npos) << d.err;
}

// `verify --certify` on the benchmark's loop (continuous, a link down drops at once): verify.json
// carries the certified value and the kind of each bounds, C6 and C3 verdict; on a held loop each
// says why it is not certifiable; the options' ranges exit 2.
TEST(CertifyCli, VerifyCertifyCarriesTheKindAndTheValue) {
  const std::string plad01 =
      std::string(PLATOON_SOURCE_DIR) + "/examples/benchmarks/arch-plad01.yaml";
  const fs::path json = scratch("verify_certify") / "verify.json";
  fs::create_directories(json.parent_path());
  const Result r = run("verify " + plad01 +
                       " --set trigger.policy=continuous --set controller.lti.timeout=0 --certify "
                       "--json " +
                       json.string());
  ASSERT_EQ(r.code, 3) << r.err;  // C3 and C7 fail on the benchmark's braking (a finding)
  EXPECT_NE(r.out.find("cert."), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  int certified = 0, c3 = 0;
  for (const auto& v : j["verdicts"]) {
    // C3's longitudinal errors: AV1's certified within the 0.5 m radius, the followers'
    // certified value beyond it (the braking), never below the run's.
    if (v["claim"] == "C3" && v["axis"] == "x") {
      ++c3;
      EXPECT_GE(v["certified_value"].get<double>(), v["measured"].get<double>());
      EXPECT_EQ(v["kind"] == "certified", v["vehicle"] == "AV1") << v["vehicle"];
      continue;
    }
    if (v["claim"] != "bounds" && v["claim"] != "C6") {
      EXPECT_FALSE(v.contains("certified_value")) << v["quantity"];
      continue;
    }
    EXPECT_EQ(v["kind"], "certified") << v["quantity"];
    EXPECT_LE(v["certified_value"].get<double>(), v["measured"].get<double>()) << v["quantity"];
    EXPECT_GE(v["certified_value"].get<double>(), v["bound"].get<double>()) << v["quantity"];
    ++certified;
  }
  EXPECT_EQ(certified, 10);
  EXPECT_EQ(c3, 4);

  const fs::path held = scratch("verify_certify") / "held.json";
  const Result h = run("verify " + plad01 + " --certify --json " + held.string());
  ASSERT_EQ(h.code, 3) << h.err;
  const nlohmann::json hj = nlohmann::json::parse(slurp(held));
  for (const auto& v : hj["verdicts"])
    if (v["claim"] == "C6") {
      EXPECT_EQ(v["kind"], "held on runs");
      EXPECT_NE(v["detail"].get<std::string>().find("not certifiable: trigger.policy periodic"),
                std::string::npos)
          << v["detail"];
    }

  for (const std::string bad :
       {"--certify --certify-step 0", "--certify --certify-step 2", "--certify --random 3"}) {
    const Result b = run("verify " + plad01 + " " + bad);
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_NE(b.err.find("--certify"), std::string::npos) << bad << ": " << b.err;
  }
}

// A --json that cannot be written is a bad argument, found before the work (exit 2).
TEST(CertifyCli, AnUnwritableJsonExitsTwoBeforeTheWork) {
  const fs::path blocker = scratch("certify_blocker");
  fs::create_directories(blocker.parent_path());
  std::ofstream(blocker) << "a file, not a folder";
  const Result r =
      run("certify " + std::string(PLATOON_SOURCE_DIR) +
          "/examples/certify/arch-plad01.yaml --json " + (blocker / "certify.json").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("certified"), std::string::npos) << r.out;  // nothing was computed
}
