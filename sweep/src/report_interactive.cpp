#include "report_interactive.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <tuple>

#include "report_js.hpp"

namespace platoon::sweep::detail {

namespace {

using nlohmann::json;

json number(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

// Inside <script>, "</" could end the element: JSON allows "<\/" for it.
std::string script_safe(std::string s) {
  for (std::size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3)
    s.replace(at, 2, "<\\/");
  return s;
}

// Every chart filters by the two selections the page's <select>s set (signals of each view).
const char* const kFilter =
    "(policy_sel == 'all' || datum.policy == policy_sel) && "
    "(claim_sel == 'all' || indexof(datum.failed_list, claim_sel) >= 0)";

json params() {
  return json::array(
      {{{"name", "policy_sel"}, {"value", "all"}}, {{"name", "claim_sel"}, {"value", "all"}}});
}

json tooltip() {
  json t = json::array();
  for (const auto& [field, title] : {std::pair{"case", "case"},
                                     {"N", "vehicles N"},
                                     {"policy", "policy"},
                                     {"s_sigma", "s_sigma"},
                                     {"s_D", "s_D"},
                                     {"ratio", "triggering ratio [%]"},
                                     {"error", "max ultimate long. error [m]"},
                                     {"interval", "min inter-event time [s]"},
                                     {"failed", "failed claims"},
                                     {"link", "scenario (click)"}})
    t.push_back({{"field", field}, {"title", title}});
  return t;
}

// A scatter of the cases: x and y are fields of the case records.
json scatter(const std::string& title, const std::string& x, const std::string& x_title,
             const std::string& y, const std::string& y_title, bool log_y, bool policies) {
  json encoding = {{"x",
                    {{"field", x},
                     {"type", "quantitative"},
                     {"title", x_title},
                     {"scale", {{"zero", false}, {"padding", 10}}}}},
                   {"y",
                    {{"field", y},
                     {"type", "quantitative"},
                     {"title", y_title},
                     {"scale", log_y ? json{{"type", "log"}, {"padding", 10}}
                                     : json{{"zero", false}, {"padding", 10}}}}},
                   {"tooltip", tooltip()},
                   {"href", {{"field", "link"}}},
                   {"shape",
                    {{"field", "pareto"},
                     {"type", "nominal"},
                     {"title", "Pareto-optimal"},
                     {"scale", {{"domain", {"no", "yes"}}, {"range", {"circle", "diamond"}}}}}}};
  if (policies) encoding["color"] = {{"field", "policy"}, {"type", "nominal"}, {"title", "policy"}};
  return {{"title", title},
          {"width", 640},
          {"height", 320},
          {"params", params()},
          {"data", {{"name", "cases"}}},
          {"transform", json::array({{{"filter", kFilter}},
                                     {{"filter", fmt::format("isValid(datum.{0}) && "
                                                             "isValid(datum.{1})",
                                                             x, y)}}})},
          {"mark", {{"type", "point"}, {"filled", true}, {"size", 60}, {"cursor", "pointer"}}},
          {"encoding", encoding}};
}

}  // namespace

std::string interactive_section(const std::vector<ReportCase>& cases,
                                const std::set<std::string>& claim_ids,
                                const std::function<bool(std::uint64_t)>& has_yaml) {
  const auto scripts = report_scripts();
  if (scripts.empty())
    return "<h2>Interactive charts</h2>\n<p>Not in this build: it found no js/node_modules "
           "(<code>bash scripts/install-deps.sh</code> installs Vega-Lite there with npm; then "
           "configure again, <code>cmake --preset release</code>, and rebuild). The figures "
           "below are the static ones.</p>\n";
  // The cases and, per case and asserted claim, one pass row (the pass-rate chart aggregates
  // them after the filters, so that the policy filter applies to it too).
  json rows = json::array(), pass_rows = json::array();
  std::set<std::string> policies;
  bool s_sigma = false, s_D = false;
  const std::size_t shown = std::min(cases.size(), kInteractiveCases);
  for (std::size_t k = 0; k < shown; ++k) {
    const ReportCase& c = cases[k];
    json failed = json::array();
    std::string failed_text;
    for (const auto& [id, ok] : c.pass)
      if (!ok) failed.push_back(id), failed_text += (failed_text.empty() ? "" : " ") + id;
    const bool linked = !failed.empty() && has_yaml(c.index);
    rows.push_back(
        {{"case", c.index},
         {"N", number(c.n)},
         {"policy", c.policy},
         {"s_sigma", number(c.s_sigma)},
         {"s_D", number(c.s_D)},
         {"ratio", number(c.ratio)},
         {"error", number(c.error)},
         {"interval", number(c.interval)},
         {"pareto", c.pareto ? "yes" : "no"},
         {"failed_list", failed},
         {"failed", failed_text.empty() ? "none" : failed_text},
         {"link", linked ? json(fmt::format("failing-case-{}.yaml", c.index)) : json(nullptr)}});
    for (const auto& [id, ok] : c.pass)
      pass_rows.push_back({{"case", c.index},
                           {"N", number(c.n)},
                           {"policy", c.policy},
                           {"claim", id},
                           {"pass", ok ? 1 : 0},
                           {"failed_list", failed}});
    if (!c.policy.empty()) policies.insert(c.policy);
    s_sigma = s_sigma || std::isfinite(c.s_sigma);
    s_D = s_D || std::isfinite(c.s_D);
  }
  const bool by_policy = !policies.empty();
  // The charts: (container id, Vega-Lite spec, which data it reads).
  std::vector<std::tuple<std::string, json, std::string>> charts;
  charts.emplace_back("chart-tradeoff",
                      scatter("Triggering ratio against tracking error (◆ Pareto-optimal)", "ratio",
                              "mean triggering ratio [% of samples]", "error",
                              "max ultimate longitudinal error [m]", false, by_policy),
                      "cases");
  if (s_sigma)
    charts.emplace_back("chart-ratio-s-sigma",
                        scatter("Triggering ratio against s_σ", "s_sigma", "s_σ", "ratio",
                                "triggers [% of samples]", false, by_policy),
                        "cases");
  if (s_D)
    charts.emplace_back("chart-ratio-s-d",
                        scatter("Triggering ratio against s_D", "s_D", "s_D [m/s²]", "ratio",
                                "triggers [% of samples]", false, by_policy),
                        "cases");
  charts.emplace_back("chart-min-interval",
                      scatter("Minimum inter-event time against N", "N", "vehicles N", "interval",
                              "min inter-event time [s]", true, by_policy),
                      "cases");
  if (!claim_ids.empty()) {
    json pass = {
        {"title",
         "Pass rate per claim against N (the policy filter applies; a claim chosen "
         "shows that claim)"},
        {"width", 640},
        {"height", 300},
        {"params", params()},
        {"data", {{"name", "passes"}}},
        {"transform",
         // The policy filter, and the chosen claim alone: "cases failing Ck" would leave
         // only its failures, a rate of 0 %.
         json::array({{{"filter", "policy_sel == 'all' || datum.policy == policy_sel"}},
                      {{"filter", "claim_sel == 'all' || datum.claim == claim_sel"}},
                      {{"aggregate", json::array({{{"op", "mean"}, {"field", "pass"}, {"as", "p"}},
                                                  {{"op", "count"}, {"as", "cases"}}})},
                       {"groupby", {"N", "claim"}}},
                      {{"calculate", "100 * datum.p"}, {"as", "rate"}}})},
        {"mark", {{"type", "point"}, {"filled", true}, {"size", 90}}},
        {"encoding",
         {{"x", {{"field", "N"}, {"type", "ordinal"}, {"title", "vehicles N"}}},
          {"xOffset", {{"field", "claim"}, {"type", "nominal"}}},
          {"y",
           {{"field", "rate"},
            {"type", "quantitative"},
            {"title", "cases passed [%]"},
            {"scale", {{"domain", {0, 100}}}}}},
          {"color", {{"field", "claim"}, {"type", "nominal"}, {"title", "claim"}}},
          {"shape", {{"field", "claim"}, {"type", "nominal"}}},
          {"tooltip", json::array({{{"field", "claim"}},
                                   {{"field", "N"}},
                                   {{"field", "rate"}, {"title", "passed [%]"}, {"format", ".1f"}},
                                   {{"field", "cases"}}})}}}};
    charts.emplace_back("chart-pass-rate", pass, "passes");
  }

  std::string h =
      "<h2>Interactive charts</h2>\n<p>Hover a point for its case; click a failing "
      "case to open its scenario YAML (<code>platoon verify failing-case-K.yaml</code> "
      "reproduces it); the filters apply to every chart.";
  if (shown < cases.size())
    h += fmt::format(
        " The first {} of {} cases are drawn here; the static figures below have "
        "them all.",
        shown, cases.size());
  h += "</p>\n<div id='filters'>policy <select id='policy-filter'><option value='all'>all"
       "</option>";
  for (const std::string& p : policies) h += fmt::format("<option>{}</option>", p);
  h += "</select> &nbsp; cases failing <select id='claim-filter'><option value='all'>any claim or "
       "none</option>";
  for (const std::string& id : claim_ids) h += fmt::format("<option>{}</option>", id);
  h += "</select></div>\n";
  for (const auto& chart : charts) h += fmt::format("<div id='{}'></div>\n", std::get<0>(chart));
  std::string versions;
  for (const ReportScript& s : scripts) {
    versions += fmt::format("{}{} {}", versions.empty() ? "" : ", ", s.name, s.version);
    h += "<script>";
    for (std::size_t k = 0; k < s.count; ++k) h += s.chunks[k];
    h += "</script>\n";
  }
  json specs = json::array();
  for (const auto& [id, spec, data] : charts)
    specs.push_back({{"id", id}, {"spec", spec}, {"data", data}});
  h += "<script>\n\"use strict\";\n";
  h += "const platoonData = {cases: " + script_safe(rows.dump()) +
       ", passes: " + script_safe(pass_rows.dump()) + "};\n";
  h += "const platoonCharts = " + script_safe(specs.dump()) + ";\n";
  // Each chart gets its data by name (one copy in the page); the views are kept on window for
  // the filters and for the browser test (tests/report/test_report_browser.mjs).
  h += R"js(window.platoonViews = {};
Promise.all(platoonCharts.map(c => {
  const spec = Object.assign({}, c.spec, {datasets: {[c.data]: platoonData[c.data]}});
  return vegaEmbed('#' + c.id, spec, {actions: false, renderer: 'svg'})
      .then(r => { window.platoonViews[c.id] = r.view; });
})).then(() => { document.body.dataset.charts = String(platoonCharts.length); },
         e => { document.body.dataset.chartError = String(e);
                document.getElementById('filters').insertAdjacentText('afterend', 'charts failed: ' + e); });
function platoonFilter(signal, value) {
  return Promise.all(Object.values(window.platoonViews).map(v => v.signal(signal, value).runAsync()));
}
document.getElementById('policy-filter').addEventListener('change', e => platoonFilter('policy_sel', e.target.value));
document.getElementById('claim-filter').addEventListener('change', e => platoonFilter('claim_sel', e.target.value));
</script>
)js";
  h += "<p class='note'>Charts drawn with " + versions +
       " (inlined; pinned by js/package-lock.json).</p>\n";
  return h;
}

}  // namespace platoon::sweep::detail
