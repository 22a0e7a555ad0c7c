// The studio's benchmark summary (web/src/bench_summary.js) on runs whose medians and
// success rates are known by hand, so its numbers are table.md's.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseRuns, mergeRuns, summarise, median, metricValue, bestValue, feasibility, environmentNames,
         filterEnvironments, formatValue, metricById } from '../../../web/src/bench_summary.js';

const run = (env, model, planner, seed, extra) => ({ id: `${env}|${model}|${planner}|${seed}`, environment: env, model, planner, seed, ...extra });
const ok = (time, length, more = {}) => ({ solved: true, time_s: time, first_solution_time_s: time / 2, length_m: length, avg_speed: length / 100,
                                          avg_jerk: 1, verified_feasible: true, time_limit_s: 30, ...more });
const fail = (more = {}) => ({ solved: false, time_s: 30, time_limit_s: 30, length_m: null, avg_speed: null, avg_jerk: null, verified_feasible: false, ...more });

// intel (unicycle): bowconnect solves all three (times 1, 3, 2: median 2); rrt solves one
// (time 5, which our checker rejects), fails one and crashes one.
// forest (bicycle): bowconnect solves two (0.5 and 1.5: median 1), rrt none.
const RUNS = [
  run('intel', 'unicycle', 'bowconnect', 1, ok(1, 10)),
  run('intel', 'unicycle', 'rrt', 1, ok(5, 50, { verified_feasible: false })),
  run('intel', 'unicycle', 'bowconnect', 2, ok(3, 30)),
  run('intel', 'unicycle', 'rrt', 2, fail({ time_s: 31.2 })),
  run('intel', 'unicycle', 'bowconnect', 3, ok(2, 20)),
  run('intel', 'unicycle', 'rrt', 3, fail({ error: 'killed by signal 9', time_s: null })),
  run('forest', 'bicycle', 'bowconnect', 1, ok(0.5, 12)),
  run('forest', 'bicycle', 'bowconnect', 2, ok(1.5, 14)),
  run('forest', 'bicycle', 'rrt', 1, fail()),
  run('forest', 'bicycle', 'rrt', 2, fail()),
];
const jsonl = (runs) => runs.map((r) => JSON.stringify(r)).join('\n') + '\n';
const planner = (s, env, name) => s.environments.find((e) => e.environment === env).planners.find((p) => p.planner === name);

test('median: odd, even, empty, non-numbers left out', () => {
  assert.equal(median([3, 1, 2]), 2);
  assert.equal(median([4, 1, 3, 2]), 2.5);
  assert.equal(median([]), null);
  assert.equal(median([null, 7, undefined]), 7);
});

test('summarise: medians and success by hand, unsolved and crashed runs included', () => {
  const s = summarise(RUNS);
  assert.deepEqual(s.environments.map((e) => [e.environment, e.model]), [['intel', 'unicycle'], ['forest', 'bicycle']]);
  assert.deepEqual(s.planners, ['bowconnect', 'rrt']);
  const b = planner(s, 'intel', 'bowconnect');
  assert.equal(b.runs, 3);
  assert.equal(b.solved, 3);
  assert.equal(b.successPercent, 100);
  assert.equal(b.median.time, 2);
  assert.equal(b.median.length, 20);
  assert.equal(b.median.speed, 0.2);
  assert.equal(b.medianFirstSolution, 1);
  assert.equal(b.censoredMedianTime, 2);
  const r = planner(s, 'intel', 'rrt');
  assert.equal(r.runs, 3);
  assert.equal(r.solved, 1);
  assert.equal(r.crashed, 1);
  assert.ok(Math.abs(r.successPercent - 100 / 3) < 1e-12);
  assert.equal(r.median.time, 5);
  // Failures at their time limit (30), not at the time they took (31.2) or none (the crash).
  assert.equal(r.censoredMedianTime, 30);
  assert.deepEqual(r.infeasible, ['intel|unicycle|rrt|1']);
  assert.equal(planner(s, 'forest', 'bowconnect').median.time, 1);
  const none = planner(s, 'forest', 'rrt');
  assert.equal(none.successPercent, 0);
  assert.equal(none.median.time, null);
  assert.equal(metricValue(none, 'time'), null);
  assert.equal(metricValue(none, 'success'), 0);
});

test('best per environment: lowest time, highest success, solved planners only', () => {
  const [intel, forest] = summarise(RUNS).environments;
  assert.equal(bestValue(intel, 'time'), 2);
  assert.equal(bestValue(intel, 'success'), 100);
  assert.equal(bestValue(intel, 'speed'), 0.5);  // rrt's one run: 50 m / 100
  assert.equal(bestValue(forest, 'time'), 1);
  assert.equal(bestValue(forest, 'length'), 13);
});

test('feasibility counts the solved runs our checker rejected', () => {
  assert.deepEqual(feasibility(summarise(RUNS)), { solved: 6, verified: 5, infeasible: ['intel|unicycle|rrt|1'] });
});

test('a line that is not JSON is named by its line number, and the good lines are kept', () => {
  const text = jsonl(RUNS.slice(0, 2)) + '{"id": "x", oops\n\n' + JSON.stringify({ no: 'id' }) + '\n' + jsonl(RUNS.slice(2, 3));
  const { runs, problems } = parseRuns(text, 'runs.jsonl');
  assert.deepEqual(runs.map((r) => r.id), [RUNS[0].id, RUNS[1].id, RUNS[2].id]);
  assert.equal(problems.length, 2);
  assert.match(problems[0], /^runs\.jsonl: line 3: not JSON/);
  assert.match(problems[1], /^runs\.jsonl: line 5: not a run record/);
});

test('a whole JSON document: an array of runs, or summary.json (refused with a pointer to runs.jsonl)', () => {
  assert.deepEqual(parseRuns(JSON.stringify(RUNS.slice(0, 3), null, 1), 'a.json').runs.length, 3);
  const summaryJson = JSON.stringify([{ environment: 'intel', model: 'unicycle', planners: [] }]);
  const r = parseRuns(summaryJson, 'summary.json');
  assert.equal(r.runs.length, 0);
  assert.match(r.problems[0], /runs\.jsonl/);
  // A plain one-line runs.jsonl is still one run.
  assert.equal(parseRuns(JSON.stringify(RUNS[0]), 'one.jsonl').runs.length, 1);
});

test('two files merged: a repeated id keeps its first record, as bowconnect bench does', () => {
  const first = jsonl(RUNS.slice(0, 5));
  // The second file repeats bowconnect seed 1 with another time, and brings the rest.
  const again = run('intel', 'unicycle', 'bowconnect', 1, ok(100, 10));
  const { runs, problems, duplicates } = mergeRuns([{ name: 'a.jsonl', text: first }, { name: 'b.jsonl', text: jsonl([again, ...RUNS.slice(5)]) + 'not json\n' }]);
  assert.equal(duplicates, 1);
  assert.equal(runs.length, RUNS.length);
  assert.equal(runs.find((r) => r.id === again.id).time_s, 1);
  assert.deepEqual(problems.length, 1);
  assert.match(problems[0], /^b\.jsonl: line 7: not JSON/);
  assert.equal(planner(summarise(runs), 'intel', 'bowconnect').median.time, 2);
});

test('environment filter and formatting', () => {
  const s = summarise(RUNS);
  assert.deepEqual(environmentNames(s), ['intel', 'forest']);
  assert.deepEqual(filterEnvironments(s, 'forest').map((e) => e.model), ['bicycle']);
  assert.equal(filterEnvironments(s, '').length, 2);
  assert.equal(formatValue(2, 'time'), '2.000');
  assert.equal(formatValue(100 / 3, 'success'), '33.3%');
  assert.equal(formatValue(null, 'time'), '—');
  assert.equal(metricById('nonsense').id, 'time');
});
