// compare.js: the problem each planner is sent, the plans made through the API (fetch
// stubbed), and the table of their answers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { compareProblem, comparePlanners, renderCompareTable, COMPARE_COLOURS } from '../../../web/src/compare.js';

const PROBLEM = { map: 'bugtrap', planner: 'bowconnect', seed: 1, time_limit_s: 10, baseline_time_limit_s: 30,
                  paused: true, params: { window_s: 2, deterministic: true } };

test('ours keep the parameters and the time limit; nobody is sent paused', () => {
  for (const name of ['bowconnect', 'bow']) {
    const { paused, ...rest } = PROBLEM;
    assert.deepEqual(compareProblem(PROBLEM, name), { ...rest, planner: name });
  }
});

test('a baseline gets the baseline budget and no BOW parameters', () => {
  const { paused, ...rest } = PROBLEM;
  assert.deepEqual(compareProblem(PROBLEM, 'rrt'), { ...rest, planner: 'rrt', time_limit_s: 30, params: {} });
  const { baseline_time_limit_s, ...noBudget } = rest;
  assert.equal(compareProblem(noBudget, 'kpiece').time_limit_s, 10);
  assert.equal(PROBLEM.paused, true, 'the scenario\'s problem is left alone');
});

function json(body, status = 200) {
  return new Response(JSON.stringify(body), { status, headers: { 'Content-Type': 'application/json' } });
}

test('comparePlanners plans once per planner in order, keeping errors as messages', async () => {
  const sent = [];
  const progress = [];
  const realFetch = globalThis.fetch;
  globalThis.fetch = async (path, init) => {
    const body = JSON.parse(init.body);
    sent.push([init.method, path, body]);
    if (body.planner === 'kpiece') return json({ error: { message: 'no such planner', field: 'planner' } }, 400);
    return json({ solved: body.planner !== 'rrt', planner: body.planner });
  };
  try {
    const results = await comparePlanners(PROBLEM, ['bowconnect', 'rrt', 'kpiece'], (n) => progress.push(n));
    assert.deepEqual(progress, ['bowconnect', 'rrt', 'kpiece']);
    assert.deepEqual(sent.map(([m, p, b]) => [m, p, b.planner, b.time_limit_s, b.paused]), [
      ['POST', '/api/plan', 'bowconnect', 10, undefined],
      ['POST', '/api/plan', 'rrt', 30, undefined],
      ['POST', '/api/plan', 'kpiece', 30, undefined],
    ]);
    assert.deepEqual(results, [
      { planner: 'bowconnect', traj: { solved: true, planner: 'bowconnect' } },
      { planner: 'rrt', traj: { solved: false, planner: 'rrt' } },
      { planner: 'kpiece', error: 'no such planner' },
    ]);
  } finally {
    globalThis.fetch = realFetch;
  }
});

// The table's cells as text, row by row (the swatch keeps its colour).
function cells(html) {
  return [...html.matchAll(/<tr>(.*?)<\/tr>/g)].map(([, row]) =>
    [...row.matchAll(/<t[dh]>(.*?)<\/t[dh]>/g)].map(([, c]) => c.replace(/^<span class="swatch" style="background:(.*)"><\/span>$/, 'swatch $1')));
}

test('the table: a header, then one row per planner with its metrics to 3 decimals', () => {
  const table = {};
  renderCompareTable(table, [
    { planner: 'bowconnect', traj: { solved: true, planning_time_s: 0.12345, metrics: { length_m: 12.3456, avg_speed: 1.5, avg_jerk: 0.01 } } },
    { planner: 'rrt', traj: { solved: false, planning_time_s: 30 } },
    { planner: 'kpiece', error: 'bad <map> & more' },
  ]);
  assert.deepEqual(cells(table.innerHTML), [
    ['', 'planner', 'time (s)', 'length (m)', 'solved', 'avg speed', 'avg jerk'],
    [`swatch ${COMPARE_COLOURS[0]}`, 'bowconnect', '0.123', '12.346', 'yes', '1.500', '0.010'],
    [`swatch ${COMPARE_COLOURS[1]}`, 'rrt', '30.000', '—', 'no', '—', '—'],
    // A message is text, escaped, not markup.
    [`swatch ${COMPARE_COLOURS[2]}`, 'kpiece', '—', '—', 'error: bad &lt;map&gt; &amp; more', '—', '—'],
  ]);
});

test('the swatch colours cycle past the palette', () => {
  const table = {};
  const results = Array.from({ length: COMPARE_COLOURS.length + 1 }, (_, i) => ({ planner: `p${i}`, traj: { solved: true } }));
  renderCompareTable(table, results);
  const rows = cells(table.innerHTML);
  assert.equal(rows.length, results.length + 1);
  assert.equal(rows.at(-1)[0], `swatch ${COMPARE_COLOURS[0]}`);
});
