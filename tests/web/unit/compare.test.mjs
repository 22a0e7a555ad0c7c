// compare.js: the problem each planner is sent, the plans made through the API (fetch
// stubbed), and the table of their answers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { compareProblem, comparePlanners, renderCompareTable, plannerColour } from '../../../web/src/compare.js';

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

// A stand-in server: runs that finish after `polls` status requests (rrt unsolved, kpiece
// refused), and DELETE cancelling.
function fakeServer({ polls = 2 } = {}) {
  const sent = [], runs = new Map();
  let next = 1;
  const fetch = async (path, init) => {
    const method = init?.method ?? 'GET';
    if (method === 'POST' && path === '/api/runs') {
      const body = JSON.parse(init.body);
      sent.push([method, path, body]);
      if (body.planner === 'kpiece') return json({ error: { message: 'no such planner', field: 'planner' } }, 400);
      const id = `r${next++}`;
      runs.set(id, { body, left: polls, status: 'running' });
      return json({ id, status: 'running' }, 201);
    }
    const id = path.split('/')[3];
    const run = runs.get(id);
    sent.push([method, path]);
    if (method === 'DELETE') {
      run.status = 'cancelled';
      return json({ id, status: 'cancelled' });
    }
    if (run.status === 'running' && --run.left <= 0) run.status = 'done';
    const solved = run.status === 'done' && run.body.planner !== 'rrt';
    return json({ id, status: run.status, time_limit_s: run.body.time_limit_s, planning_time_s: 0.5, message: solved ? '' : 'no path',
                  trajectory: solved ? { solved: true, planner: run.body.planner } : null });
  };
  return { sent, fetch };
}

test('comparePlanners runs each planner in turn to its end, keeping errors as messages', async () => {
  const progress = [];
  const realFetch = globalThis.fetch;
  const server = fakeServer();
  globalThis.fetch = server.fetch;
  try {
    const results = await comparePlanners(PROBLEM, ['bowconnect', 'rrt', 'kpiece'], (n) => progress.push(n), { pollMs: 1 });
    assert.deepEqual(progress, ['bowconnect', 'rrt', 'kpiece']);
    assert.deepEqual(server.sent.filter(([m]) => m === 'POST').map(([, , b]) => [b.planner, b.time_limit_s, b.paused]),
                     [['bowconnect', 10, undefined], ['rrt', 30, undefined], ['kpiece', 30, undefined]]);
    assert.deepEqual(results, [
      { planner: 'bowconnect', status: 'done', timeLimit: 10, traj: { solved: true, planner: 'bowconnect' } },
      { planner: 'rrt', status: 'done', timeLimit: 30, traj: { solved: false, planning_time_s: 0.5, message: 'no path' } },
      { planner: 'kpiece', error: 'no such planner' },
    ]);
  } finally {
    globalThis.fetch = realFetch;
  }
});

test('cancelling a comparison cancels the planner running and skips the rest', async () => {
  const realFetch = globalThis.fetch;
  const server = fakeServer({ polls: 1e9 });
  globalThis.fetch = server.fetch;
  const abort = new AbortController();
  try {
    const pending = comparePlanners(PROBLEM, ['bowconnect', 'bow', 'rrt'], null, { signal: abort.signal, pollMs: 1 });
    await new Promise((resolve) => setTimeout(resolve, 20));
    abort.abort();
    const results = await pending;
    assert.deepEqual(results.map((r) => [r.planner, r.status]), [['bowconnect', 'cancelled']]);
    assert.ok(server.sent.some(([m, p]) => m === 'DELETE' && p === '/api/runs/r1'));
    assert.equal(server.sent.filter(([m]) => m === 'POST').length, 1);
  } finally {
    globalThis.fetch = realFetch;
  }
});

// The table's cells as text, row by row (the swatch keeps its colour).
function cells(html) {
  return [...html.matchAll(/<tr>(.*?)<\/tr>/g)].map(([, row]) =>
    [...row.matchAll(/<t[dh]>(.*?)<\/t[dh]>/g)].map(([, c]) => c.replace(/^<span class="swatch" style="background:(.*)"><\/span>$/, 'swatch $1')));
}

test('the table: a header, then one row per planner with its time, limit and metrics', () => {
  const table = {};
  renderCompareTable(table, [
    { planner: 'bowconnect', status: 'done', timeLimit: 5, traj: { solved: true, planning_time_s: 0.12345, metrics: { length_m: 12.3456, avg_speed: 1.5, avg_jerk: 0.01 } } },
    { planner: 'rrt', status: 'done', timeLimit: 30, traj: { solved: false, planning_time_s: 30 } },
    { planner: 'sst', status: 'cancelled', timeLimit: 30, traj: { solved: false, planning_time_s: 2 } },
    { planner: 'kpiece', error: 'bad <map> & more' },
  ]);
  assert.deepEqual(cells(table.innerHTML), [
    ['', 'planner', 'time (s)', 'limit (s)', 'length (m)', 'solved', 'avg speed (m/s)', 'avg jerk (m/s³)'],
    [`swatch ${plannerColour('bowconnect')}`, 'bowconnect', '0.123', '5.0', '12.35', 'yes', '1.50', '0.01'],
    [`swatch ${plannerColour('rrt')}`, 'rrt', '30.000', '30.0', '—', 'no', '—', '—'],
    [`swatch ${plannerColour('sst')}`, 'sst', '2.000', '30.0', '—', 'cancelled', '—', '—'],
    // A message is text, escaped, not markup.
    [`swatch ${plannerColour('kpiece')}`, 'kpiece', '—', '—', '—', 'error: bad &lt;map&gt; &amp; more', '—', '—'],
  ]);
});

test('each planner has one colour, whatever else is compared; unknown names get a spare one', () => {
  const known = ['bowconnect', 'bow', 'rrt', 'sst', 'est', 'kpiece', 'pdst'].map(plannerColour);
  assert.equal(new Set(known).size, known.length);
  assert.equal(plannerColour('someone-new'), plannerColour('someone-new'));
  assert.ok(!known.includes(plannerColour('someone-new')));
});
