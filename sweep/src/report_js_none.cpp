// A build without js/node_modules (scripts/install-deps.sh runs npm ci there): no JavaScript,
// so `platoon sweep --report` writes the static report only, and says so in it.
#include "report_js.hpp"

namespace platoon::sweep::detail {

std::span<const ReportScript> report_scripts() noexcept {
  return {};
}

}  // namespace platoon::sweep::detail
