// The interactive sweep report in a real browser (issue 27): headless Chromium, driven by
// puppeteer-core from js/node_modules, loads report.html from disk with the network cut off and
// checks that every chart rendered marks, that hovering a point shows its case id, that a
// failing case's link resolves to the YAML the sweep wrote, and that the policy filter leaves
// exactly that policy's cases. Screenshots go to OUT (the CI artifacts).
//   node test_report_browser.mjs REPORT_DIR OUT_DIR
// Exit 0 pass, 1 fail, 77 skipped (no Chromium or no puppeteer-core: said why).
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const [reportDir, outDir] = process.argv.slice(2);
const require = createRequire(import.meta.url);
let puppeteer;
try {
  puppeteer = require(path.resolve(path.dirname(fileURLToPath(import.meta.url)),
                                   '../../js/node_modules/puppeteer-core'));
} catch (e) {
  console.log('SKIP: puppeteer-core is not in js/node_modules (bash scripts/install-deps.sh)');
  process.exit(77);
}
const chromium = ['/usr/bin/chromium-headless-shell', '/usr/bin/chromium'].find(fs.existsSync);
if (!chromium) {
  console.log('SKIP: no chromium-headless-shell (bash scripts/install-deps.sh)');
  process.exit(77);
}

let failures = 0;
const expect = (cond, what) => {
  console.log(`${cond ? 'ok  ' : 'FAIL'} ${what}`);
  if (!cond) failures++;
};

fs.mkdirSync(outDir, { recursive: true });
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: 'shell',
  args: ['--no-sandbox', '--disable-gpu', '--allow-file-access-from-files'],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1100, height: 900 });
  // No network at view time: anything the page asks for that is not a file is a failure.
  // A click on a failing case's point navigates to its YAML: recorded, and stopped there so the
  // page stays (Chromium would download the file; an aborted one shows an error page).
  const requests = [], opened = [];
  await page.setRequestInterception(true);
  page.on('request', r => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) {
      requests.push(r.url());
      r.abort();
    } else if (r.isNavigationRequest() && r.url().endsWith('.yaml')) {
      opened.push(r.url());
      r.respond({ status: 204 });  // No Content: the browser stays on the report
    } else {
      r.continue();
    }
  });
  const errors = [];
  page.on('pageerror', e => errors.push(String(e)));
  await page.goto('file://' + path.resolve(reportDir, 'report.html'));
  await page.waitForFunction(() => document.body.dataset.charts || document.body.dataset.chartError,
                             { timeout: 30000 });
  const state = await page.evaluate(() => ({
    charts: Number(document.body.dataset.charts || 0),
    error: document.body.dataset.chartError || '',
    containers: [...document.querySelectorAll('[id^=chart-]')].map(d => d.id),
  }));
  expect(state.error === '', `the charts rendered without an error ${state.error}`);
  expect(state.charts === state.containers.length && state.charts >= 4,
         `every chart rendered (${state.charts} of ${state.containers.length})`);
  expect(errors.length === 0, `no script errors ${errors.join('; ')}`);
  expect(requests.length === 0, `no network requests ${requests.join(' ')}`);
  for (const id of state.containers) {
    const marks = await page.$$eval(`#${id} svg g.mark-symbol.role-mark path`, ps => ps.length);
    expect(marks > 0, `${id} has ${marks} points`);
  }
  await page.screenshot({ path: path.join(outDir, 'report-interactive.png'), fullPage: true });

  // Hover a point of the trade-off chart: the tooltip shows its case id.
  const point = await page.$('#chart-tradeoff svg g.mark-symbol.role-mark path');
  await point.scrollIntoView();
  const box = await point.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForSelector('#vg-tooltip-element.visible', { timeout: 5000 }).catch(() => {});
  const tip = await page.$eval('#vg-tooltip-element', e => e.innerText).catch(() => '');
  expect(/case\s*\d+/.test(tip), `hovering a point shows its case id: ${JSON.stringify(tip.slice(0, 80))}`);
  await page.screenshot({ path: path.join(outDir, 'report-tooltip.png') });

  // A failing case's link: in the page, and on its point (a click opens its YAML).
  const html = await page.$$eval("a[href^='failing-case-']", as => as.map(a => a.getAttribute('href')));
  expect(html.length > 0, `the page links ${html.length} failing cases`);
  expect(html.every(h => fs.existsSync(path.join(reportDir, h))),
         'every link in the page resolves to a file beside the report');
  const linked = await page.$$eval('#chart-tradeoff svg g.mark-symbol.role-mark path', ps =>
      ps.map((p, k) => [k, (p.getAttribute('aria-label') || '').match(/scenario \(click\): (failing-case-\d+\.yaml)/)])
        .filter(([, m]) => m).map(([k, m]) => [k, m[1]]));
  expect(linked.length > 0, `${linked.length} points carry their failing case's YAML`);
  if (linked.length > 0) {
    const [k, file] = linked[0];
    const paths = await page.$$('#chart-tradeoff svg g.mark-symbol.role-mark path');
    await paths[k].scrollIntoView();
    const b = await paths[k].boundingBox();
    await page.mouse.click(b.x + b.width / 2, b.y + b.height / 2);
    for (let t = 0; t < 50 && opened.length === 0; ++t) await new Promise(r => setTimeout(r, 100));
    const url = opened[0] || '';
    expect(url.endsWith('/' + file) && fs.existsSync(new URL(url).pathname),
           `clicking case ${file}'s point opens ${url || 'nothing'}, a file the sweep wrote`);
  }

  // The policy filter: only that policy's cases stay.
  const options = await page.$$eval('#policy-filter option', os => os.map(o => o.value).filter(v => v !== 'all'));
  expect(options.length > 0, `the policy filter offers ${options.join(', ')}`);
  if (options.length > 0) {
    const policy = options[0];
    const expected = await page.evaluate(p => platoonData.cases
        .filter(c => c.policy === p && c.ratio !== null && c.error !== null).length, policy)
        .catch(() => -1);
    await page.select('#policy-filter', policy);
    await page.waitForFunction(n => document.querySelectorAll('#chart-tradeoff svg g.mark-symbol.role-mark path').length === n,
                               { timeout: 5000 }, expected).catch(() => {});
    const shown = await page.$$eval('#chart-tradeoff svg g.mark-symbol.role-mark path', ps => ps.length);
    expect(shown === expected && expected > 0, `filtering by ${policy} leaves its ${expected} cases (${shown} drawn)`);
    await page.screenshot({ path: path.join(outDir, 'report-filtered.png'), fullPage: true });
  }
} finally {
  await browser.close();
}
console.log(failures ? `FAIL: ${failures} check(s)` : 'ok: the report works in a browser');
process.exit(failures ? 1 : 0);
