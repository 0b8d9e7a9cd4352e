// `platoon certify` (docs/certification.md): certified bounds on a switched linear system's
// outputs. Exit 0 when every bound is certified; 3 when one is not (falsified, inconclusive or
// not certifiable), as a failed claim.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "platoon/io/output.hpp"
#include "platoon/sweep/certify.hpp"
#include "run_support.hpp"

namespace platoon::cli {

int cmd_certify(const CertifyOptions& o) {
  const proofs::LinearReachProblem p = sweep::load_certify_spec(o.spec);
  const std::filesystem::path json = o.json.empty() ? "" : json_output_path(o.json, "");
  const auto t0 = std::chrono::steady_clock::now();
  const proofs::LinearReachResult r = proofs::certify_linear_reach(p);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.json.empty())
    io::write_file_atomic(json, sweep::certify_json(p, r).dump(2) + "\n", "--json");
  std::cout << sweep::certify_summary_text(p, r, seconds);
  if (!o.json.empty()) std::cout << "certify.json: " << o.json << "\n";
  for (const auto& out : r.outputs)
    if (out.verdict != proofs::CertifiedVerdict::certified) return 3;
  return 0;
}

}  // namespace platoon::cli
