#pragma once
// The JavaScript the interactive sweep report inlines (docs/sweeps.md, "The report"): the
// minified Vega, Vega-Lite and vega-embed that scripts/install-deps.sh puts in js/node_modules
// (npm ci, versions pinned by js/package-lock.json), embedded at build time by
// cmake/embed_js.py. A build that found no js/node_modules has none, and the report is static.
#include <cstddef>
#include <span>
#include <string_view>

namespace platoon::sweep::detail {

struct ReportScript {
  std::string_view name, version;  // "vega-lite", "5.21.0"
  const char* const* chunks;       // the file, in pieces under 60,000 bytes each
  std::size_t count;
};

// In load order (vega, vega-lite, vega-embed); empty without js/node_modules.
std::span<const ReportScript> report_scripts() noexcept;

}  // namespace platoon::sweep::detail
