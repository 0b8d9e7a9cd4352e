// What a certified range adds to a claim's verdict (certified_loop.hpp).
#include <fmt/format.h>

#include "platoon/proofs_numeric/certified_loop.hpp"

namespace platoon::proofs {

void add_certified(Verdict& v, bool lower, double value, double time, const CertifiedLoop& loop) {
  v.certified_value = value;
  const bool proves = lower ? value >= v.bound : value <= v.bound;
  // The run is one of the loop's: past its certified value, the enclosure or the assembly is
  // wrong, and nothing it says is certified.
  const bool contradicted = lower ? v.measured < value : v.measured > value;
  const char* side = lower ? ">=" : "<=";
  if (proves) {
    v.certified = v.pass && !contradicted;
    v.detail += fmt::format("; certified {} {:.6g} (step from {:g} s) for {}", side, value, time,
                            loop.basis());
  } else {
    v.detail += fmt::format("; certified only {} {:.6g}, beyond the bound: not proved ({})", side,
                            value, loop.basis());
  }
  if (contradicted)
    v.detail += fmt::format(
        "; THE RUN IS PAST ITS CERTIFIED VALUE by {:.3g}: a bug "
        "(docs/certification.md)",
        lower ? value - v.measured : v.measured - value);
}

void add_not_certifiable(Verdict& v, const std::string& why) {
  v.detail += "; not certifiable: " + why;
}

}  // namespace platoon::proofs
