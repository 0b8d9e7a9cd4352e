// `platoon falsify` (docs/falsify.md): the falsifier of sweep/falsify.hpp behind the CLI.
// Exit 3 when it found an input that violates the claim (or makes the run diverge), 0 when the
// smallest margin it found is not negative.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "platoon/sweep/falsify.hpp"
#include "run_support.hpp"

namespace platoon::cli {

int cmd_falsify(const FalsifyOptions& o) {
  const sweep::FalsifySpec spec = sweep::load_falsify_spec(o.spec);
  sweep::FalsifyOptions fo;
  fo.out = o.out.empty() ? std::filesystem::path("out") / spec.name : std::filesystem::path(o.out);
  fo.jobs = o.jobs;
  fo.resume = o.resume;
  fo.progress = !o.quiet;
  const sweep::FalsifyResult r = sweep::run_falsify(spec, fo);
  if (r.interrupted) {
    std::cerr << fmt::format(
        "platoon: falsification interrupted; the evaluations in {}/history.jsonl are kept, and "
        "the search continues, to the same answer, by:\n  platoon falsify {} --out {} --resume\n",
        fo.out.string(), o.spec, fo.out.string());
    return interrupted_exit_code();
  }
  std::cout << r.summary_text;
  return r.worst.margin < 0 ? 3 : 0;
}

}  // namespace platoon::cli
