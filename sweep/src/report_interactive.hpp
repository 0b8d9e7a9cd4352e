#pragma once
// The interactive part of a sweep's report.html (docs/sweeps.md, "The report"): Vega-Lite charts
// of the cases — hover a point for its case, filter by policy and by failing claim, click a
// failing case to open its YAML — with Vega, Vega-Lite and vega-embed inlined (report_js.hpp),
// so the file needs no network; or, in a build without them, a paragraph saying why not.
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "report_case.hpp"

namespace platoon::sweep::detail {

// At most this many cases go into the charts (the first by index): the data is inlined.
inline constexpr std::size_t kInteractiveCases = 20000;

// `has_yaml(k)`: the sweep wrote failing-case-k.yaml beside the report.
std::string interactive_section(const std::vector<ReportCase>& cases,
                                const std::set<std::string>& claim_ids,
                                const std::function<bool(std::uint64_t)>& has_yaml);

}  // namespace platoon::sweep::detail
