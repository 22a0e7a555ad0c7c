// The studio's benchmark view in a real browser (Debian's chromium driven by playwright-core)
// against a real server: a runs.jsonl with known medians gives the table (best in bold) and a
// chart per environment; the metric and environment filter go to the URL, and a reload on
// that URL keeps them; a line that is not JSON is named, and the other lines are kept.
//
//   node tests/web/bench_view_test.mjs SERVER_BINARY SOURCE_DIR
import assert from 'node:assert/strict';
import { startServer, launchBrowser, suite, href, waitStatus, statusOf } from './support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const RUNS = `${src}/tests/web/fixtures/bench_runs.jsonl`;
const MORE = `${src}/tests/web/fixtures/bench_runs_more.jsonl`;  // a repeated id, a bad line, one more environment
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();
const { check, finish } = suite('bench view', browser, server);
const query = async (page, k) => new URL(await href(page)).searchParams.get(k);
const ready = (page) => page.waitForFunction(() => document.getElementById('status').textContent === 'ready', null, { timeout: 30000 });
const load = async (page, files) => {
  await page.getByTestId('bench-file').setInputFiles(files);
  await page.waitForFunction(() => document.querySelectorAll('#bench-table tr[data-env]').length > 0);
};
// A table cell's median and success, and which of them are bold.
const cell = (page, env, planner) =>
  page.evaluate(([env, planner]) => {
    const td = [...document.querySelectorAll('#bench-table tr')].find((r) => r.dataset.env === env)
      ?.querySelector(`td[data-planner="${planner}"]`);
    if (!td) return null;
    const m = td.querySelector('.bench-median'), s = td.querySelector('.bench-success');
    return { median: m?.textContent, success: s?.textContent ?? null,
             medianBold: m?.parentElement.tagName === 'STRONG', successBold: s?.parentElement.tagName === 'STRONG' };
  }, [env, planner]);
// The charts' pixels: how many are coloured (the bars) and a digest that changes on a redraw.
const chartPixels = (page) =>
  page.evaluate(() => [...document.querySelectorAll('#bench-charts canvas')].map((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let coloured = 0, digest = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] > 0 && Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) coloured++;
      digest = (digest * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2] + d[i + 3]) % 1000000007;
    }
    return { coloured, digest };
  }));

await check('a runs.jsonl gives the table with its medians, best in bold, a chart per environment and the feasibility count', async (page) => {
  await page.goto(base);
  await ready(page);
  await load(page, RUNS);
  assert.match(await page.getByTestId('bench-message').textContent(), /^10 runs from bench_runs\.jsonl/);
  assert.deepEqual(await page.locator('#bench-table tr[data-env]').evaluateAll((rs) => rs.map((r) => r.dataset.env)),
                   ['intel (unicycle)', 'forest (bicycle)']);
  assert.deepEqual(await cell(page, 'intel (unicycle)', 'bowconnect'), { median: '0.020', success: '100.0%', medianBold: true, successBold: true });
  assert.deepEqual(await cell(page, 'intel (unicycle)', 'rrt'), { median: '6.000', success: '66.7%', medianBold: false, successBold: false });
  assert.deepEqual(await cell(page, 'forest (bicycle)', 'bowconnect'), { median: '1.500', success: '100.0%', medianBold: false, successBold: true });
  assert.deepEqual(await cell(page, 'forest (bicycle)', 'rrt'), { median: '0.500', success: '50.0%', medianBold: true, successBold: false });
  // The solution our checker rejected stands out, by count and by id.
  const feas = page.getByTestId('bench-feasibility');
  assert.match(await feas.textContent(), /7 of 8 solved runs pass our checker; 1 do not: intel\|unicycle\|rrt\|2; 1 runs crashed/);
  assert.equal(await feas.evaluate((e) => e.classList.contains('bench-warning')), true);
  assert.match(await page.locator('#bench-table tr[data-env="intel (unicycle)"] td[data-planner="rrt"]').textContent(), /1 infeasible/);
  const px = await chartPixels(page);
  assert.equal(px.length, 2, 'one chart per environment and model');
  for (const p of px) assert.ok(p.coloured > 200, `a chart without bars (${p.coloured} coloured pixels)`);
  assert.equal(await query(page, 'benchMetric'), null, 'the default metric keeps the URL as it was');
});

await check('the metric and environment go to the URL, redraw the view, and survive a reload', async (page) => {
  await page.goto(`${base}/?map=forest`);
  await ready(page);
  await load(page, RUNS);
  const before = await chartPixels(page);
  await page.getByTestId('bench-metric').selectOption('length');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('benchMetric') === 'length');
  assert.equal(await query(page, 'map'), 'forest', 'the scenario left in the URL');
  assert.match(await page.locator('#bench-table caption').textContent(), /^median length \(m\)/);
  assert.deepEqual(await cell(page, 'intel (unicycle)', 'bowconnect'), { median: '20.000', success: '100.0%', medianBold: true, successBold: true });
  assert.deepEqual(await cell(page, 'forest (bicycle)', 'rrt'), { median: '11.000', success: '50.0%', medianBold: true, successBold: false });
  const after = await chartPixels(page);
  assert.equal(after.length, 2);
  for (const p of after) assert.ok(p.coloured > 200, `a chart without bars after the switch (${p.coloured} coloured pixels)`);
  assert.notEqual(after[0].digest, before[0].digest, 'the chart was not redrawn');
  // Success is a metric of its own: the cells hold only it.
  await page.getByTestId('bench-metric').selectOption('success');
  assert.deepEqual(await cell(page, 'forest (bicycle)', 'bowconnect'), { median: '100.0%', success: null, medianBold: true, successBold: false });
  await page.getByTestId('bench-metric').selectOption('length');
  await page.getByTestId('bench-env').selectOption('forest');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('benchEnv') === 'forest');
  assert.equal(await page.locator('#bench-table tr[data-env]').count(), 1);
  assert.equal((await chartPixels(page)).length, 1);
  // A reload on that URL: the choices are kept, and the next load shows them.
  await page.goto(await href(page));
  await ready(page);
  assert.equal(await page.getByTestId('bench-metric').inputValue(), 'length');
  assert.equal(await page.getByTestId('bench-env').inputValue(), 'forest');
  assert.equal(await query(page, 'benchMetric'), 'length');
  await load(page, RUNS);
  assert.deepEqual(await page.locator('#bench-table tr[data-env]').evaluateAll((rs) => rs.map((r) => r.dataset.env)), ['forest (bicycle)']);
  assert.deepEqual(await cell(page, 'forest (bicycle)', 'bowconnect'), { median: '13.000', success: '100.0%', medianBold: false, successBold: true });
  // The studio's own controls still follow the URL.
  assert.equal(await page.locator('#map').inputValue(), 'forest');
});

await check('two files merge; a line that is not JSON is named and the rest is kept', async (page) => {
  await page.goto(base);
  await ready(page);
  await load(page, [RUNS, MORE]);
  const problems = await page.getByTestId('bench-problems').locator('li').allTextContents();
  assert.equal(problems.length, 1, problems.join(' | '));
  assert.match(problems[0], /^bench_runs_more\.jsonl: line 2: not JSON/);
  assert.ok(await page.getByTestId('bench-problems').isVisible(), 'the problem is not visible');
  assert.match(await page.getByTestId('bench-message').textContent(), /^11 runs from bench_runs\.jsonl, bench_runs_more\.jsonl; 1 repeated ids ignored/);
  // The repeat (99 s) did not replace the first record.
  assert.equal((await cell(page, 'intel (unicycle)', 'bowconnect')).median, '0.020');
  assert.equal((await cell(page, 'office (unicycle)', 'bowconnect')).median, '4.000');
  assert.equal(await cell(page, 'office (unicycle)', 'rrt').then((c) => c.median), undefined, 'rrt has no office runs');
  // A file of nothing but a bad line: the message, and the view emptied.
  await page.getByTestId('bench-file').setInputFiles({ name: 'broken.jsonl', mimeType: 'application/json', buffer: Buffer.from('{"id": \n') });
  await page.waitForFunction(() => /^broken\.jsonl: line 1: not JSON/.test(document.querySelector('#bench-problems li')?.textContent ?? ''));
  assert.match(await page.getByTestId('bench-message').textContent(), /^0 runs from broken\.jsonl/);
  assert.equal(await page.locator('#bench-table tr').count(), 0);
});

await finish();
