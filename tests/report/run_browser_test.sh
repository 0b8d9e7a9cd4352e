#!/usr/bin/env bash
# ctest report_in_browser: a small sweep with failing cases and two policies, its report, and
# the report checked in headless Chromium (test_report_browser.mjs). Screenshots in ARTIFACTS.
#   run_browser_test.sh PLATOON_BINARY ARTIFACTS_DIR
# Exit 77 (ctest: skipped) when Node.js, Chromium or puppeteer-core is missing, saying which;
# with PLATOON_REQUIRE_BROWSER=1 (CI) such a skip is a failure.
set -euo pipefail
if [[ "${PLATOON_REQUIRE_BROWSER:-0}" == 1 ]]; then
  skip() { echo "FAIL (PLATOON_REQUIRE_BROWSER=1): $*"; exit 1; }
else
  skip() { echo "SKIP: $*"; exit 77; }
fi
binary="$1" artifacts="$2"
here="$(cd "$(dirname "$0")" && pwd)"
command -v node >/dev/null || skip "no node (bash scripts/install-deps.sh)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/spec.yaml" <<'YAML'
name: browser
cases: 16
seed: 5
vehicles: {count: [2, 5]}
vary:
  duration: {values: [2]}
  metrics.t_settle: {values: [1]}
  trigger.policy: {values: [self, periodic]}
  trigger.s_sigma: [0.05, 0.2]
  trigger.s_D: [0.03, 0.1]
YAML
"$binary" sweep "$work/spec.yaml" -q -j 1 --out "$work/sweep" > /dev/null || [[ $? == 3 ]]
"$binary" sweep --report "$work/sweep" > /dev/null
grep -q "id='chart-tradeoff'" "$work/sweep/report.html" ||
  skip "this build's report is static (no js/node_modules at configure time)"
status=0
node "$here/test_report_browser.mjs" "$work/sweep" "$artifacts" || status=$?
[[ $status == 77 ]] && skip "the browser test could not start (above)"
exit $status
