// state.js: the URL round trip of a scenario, the event fold behind the live view and the
// timeline, the problem sent to the server, and saved scenario documents.
import { test as nodeTest } from 'node:test';
import assert from 'node:assert/strict';
import {
  state, loadScenarioFromUrl, saveScenarioToUrl, scenarioFromQuery, scenarioToQuery, newRun, applyEvent,
  runAt, currentProblem, scenarioDocument, applyScenarioDocument, applyWholeTree, streamWasThinned,
} from '../../../web/src/state.js';

const DEFAULTS = structuredClone(state.scenario);
const fresh = () => structuredClone(DEFAULTS);
// Each test starts from the page's initial state. (A wrapper, not beforeEach: Node 18's
// top-level hooks are not to be relied on.)
const test = (name, fn) => nodeTest(name, () => {
  state.scenario = fresh();
  state.mapInfo = null;
  state.run = null;
  return fn();
});

const CUSTOM = { kind: 'planar', bounds: [0, 0, 10, 10], obstacles: [{ type: 'circle', center: [5, 5], radius: 1 }] };

test('a scenario saved to the query loads back equal, poses exactly (a rounded pose is another run)', () => {
  const saved = {
    ...fresh(), map: 'maze', model: 'bicycle', planner: 'bow', seed: 42, timeLimit: 2.5, deterministic: true, paused: true,
    start: [1.23456, -2.0004, 3.14159], goal: [9.8765, 8], goalRadius: 0.75,
    params: { window_s: 2.5, max_control_steps: 7, use_gp: false }, customMap: CUSTOM,
  };
  const loaded = scenarioFromQuery(scenarioToQuery(saved), fresh());
  assert.deepEqual(loaded, saved);
  const pi = scenarioFromQuery(scenarioToQuery({ ...saved, start: [0.1 + 0.2, Math.PI / 4, -1e-300] }), fresh());
  assert.deepEqual(pi.start, [0.1 + 0.2, Math.PI / 4, -1e-300]);
});

test('the query holds parameters as p.NAME with JSON values and the edited map as JSON', () => {
  const q = new URLSearchParams(scenarioToQuery({ ...fresh(), params: { window_s: 2.5, use_gp: false }, customMap: CUSTOM }));
  assert.equal(q.get('p.window_s'), '2.5');
  assert.equal(q.get('p.use_gp'), 'false');
  assert.deepEqual(JSON.parse(q.get('custom')), CUSTOM);
  // Unset fields stay out of the link.
  for (const k of ['start', 'goal', 'goalRadius', 'model']) assert.equal(q.has(k), false, k);
});

test('the defaults survive a round trip, and an empty query changes nothing', () => {
  assert.deepEqual(scenarioFromQuery(scenarioToQuery(fresh()), fresh()), DEFAULTS);
  assert.deepEqual(scenarioFromQuery('', fresh()), DEFAULTS);
});

test('a hand-edited or cut-short query loads what is valid and lists what it ignored', () => {
  const ignored = [];
  const s = scenarioFromQuery('?seed=abc&goalRadius=x&deterministic=yes&map=forest&p.window_s=abc&p.workers=4&start=1,,2&goal=3,4' +
                              `&custom=${encodeURIComponent(JSON.stringify(CUSTOM).slice(0, 30))}`, fresh(), ignored);
  assert.equal(s.seed, 1);
  assert.equal(s.goalRadius, null);
  assert.equal(s.deterministic, false);
  assert.equal(s.map, 'forest');
  assert.deepEqual(s.params, { workers: 4 });
  assert.equal(s.start, null);
  assert.deepEqual(s.goal, [3, 4]);
  assert.equal(s.customMap, null);
  assert.deepEqual(ignored.map((w) => w.split(/[= ]/)[0]), ['p.window_s', 'seed', 'deterministic', 'start', 'goalRadius', 'the']);
  assert.match(ignored.at(-1), /^the edited map .*cut short/);
});

test('loadScenarioFromUrl and saveScenarioToUrl go through location and history', () => {
  const urls = [];
  globalThis.location = { pathname: '/studio/', search: '?map=forest&seed=7&p.window_s=3' };
  globalThis.history = { replaceState: (_state, _title, url) => urls.push(url) };
  try {
    loadScenarioFromUrl();
    assert.equal(state.scenario.map, 'forest');
    assert.equal(state.scenario.seed, 7);
    assert.deepEqual(state.scenario.params, { window_s: 3 });
    saveScenarioToUrl();
    assert.equal(urls.length, 1);
    assert.equal(urls[0], `/studio/?${scenarioToQuery(state.scenario)}`);
    assert.match(urls[0], /^\/studio\/\?map=forest&.*seed=7&.*p\.window_s=3$/);
  } finally {
    delete globalThis.location;
    delete globalThis.history;
  }
});

const EVENTS = [
  { type: 'run', planner: 'bowconnect', t: 0 },
  { type: 'tree', worker: 0, direction: 'forward', edges: [{ points: [[0, 0]] }], t: 0.1 },
  { type: 'window', worker: 0, direction: 'forward', candidates: [], chosen: -1, t: 0.2 },
  { type: 'tree', worker: 1, direction: 'backward', edges: [{ points: [[9, 9]] }], t: 0.3 },
  { type: 'window', worker: 1, direction: 'backward', grid: { size: 2 }, candidates: [], chosen: 0, t: 0.4 },
  { type: 'tree', worker: 0, direction: 'forward', edges: [{ points: [[1, 1]] }, { points: [[2, 2]] }], t: 0.5 },
  { type: 'window', worker: 0, direction: 'forward', candidates: [], chosen: 0, t: 0.6 },
  { type: 'solution', positions: [[0, 0], [9, 9]], t: 0.7 },
  { type: 'done', solved: true, planning_time_s: 0.8, t: 0.8 },
];

function liveRun() {
  newRun('r1');
  for (const m of EVENTS) applyEvent(m);
  return state.run;
}

test('applyEvent folds the stream into trees, windows, the solution and done', () => {
  const run = liveRun();
  assert.equal(run.events.length, EVENTS.length);
  assert.deepEqual([...run.trees.keys()], [0, 1]);
  assert.equal(run.trees.get(0).direction, 'forward');
  assert.equal(run.trees.get(0).edges.length, 3);
  assert.equal(run.trees.get(1).direction, 'backward');
  assert.equal(run.windows, 3);
  assert.equal(run.lastWindow, EVENTS[4]);  // the last window that carries a grid
  assert.deepEqual(run.solution, [[0, 0], [9, 9]]);
  assert.equal(run.done, EVENTS[8]);
});

test('the time limit: in the link, sent as time_limit_s, the map\'s own when empty, refused when not positive', () => {
  assert.equal(new URLSearchParams(scenarioToQuery({ ...fresh(), timeLimit: 12.5 })).get('timeLimit'), '12.5');
  assert.equal(scenarioFromQuery('?timeLimit=12.5', fresh()).timeLimit, 12.5);
  for (const bad of ['0', '-3', 'abc', '']) assert.equal(scenarioFromQuery(`?timeLimit=${bad}`, fresh()).timeLimit, null, bad);
  state.mapInfo = { problem: { map: 'bugtrap', time_limit_s: 5, params: {} } };
  assert.equal(currentProblem().time_limit_s, 5);
  state.scenario.timeLimit = 0.75;
  assert.equal(currentProblem().time_limit_s, 0.75);
});

test('a saved scenario without a time limit field keeps its problem\'s time_limit_s', () => {
  applyScenarioDocument({ format: 'bowconnect-studio-scenario', scenario: { map: 'forest' }, problem: { time_limit_s: 20 } });
  assert.equal(state.scenario.timeLimit, 20);
  assert.equal(currentProblem().time_limit_s, 20);
  applyScenarioDocument({ format: 'bowconnect-studio-scenario', scenario: { map: 'forest', timeLimit: null }, problem: { time_limit_s: 20 } });
  assert.equal(state.scenario.timeLimit, null);  // saved as "the map's own": stays so
});

test('windows the stream sampled out still count: each window message says how many it skipped', () => {
  newRun('r');
  applyEvent({ type: 'window', worker: 0, skipped: 0, candidates: [] });
  applyEvent({ type: 'window', worker: 1, skipped: 41, candidates: [] });
  assert.equal(state.run.windows, 43);
});

test('a stream that left edges out says so, and the whole tree replaces the streamed one', () => {
  newRun('r');
  applyEvent({ type: 'tree', worker: 0, direction: 'forward', edges: [{ parent: 0, from: [0, 0], states: 3, points: [[1, 1]] }] });
  assert.equal(streamWasThinned(state.run), false);
  applyEvent({ type: 'notice', code: 'tree_thinned', message: 'some edges are left out' });
  assert.equal(streamWasThinned(state.run), true);
  applyWholeTree([{ worker: 0, direction: 'forward', edges: [{ parent: 0, from: [0, 0], points: [[0.5, 0.5], [1, 1]] }, { parent: 2, from: [1, 1], points: [[2, 2]] }] }]);
  assert.equal(state.run.trees.get(0).edges.length, 2);
});

test('applyEvent without a run does nothing', () => {
  applyEvent(EVENTS[1]);
  assert.equal(state.run, null);
});

test('runAt(run, k) folds exactly the first k events', () => {
  const run = liveRun();
  const at = (k) => runAt(run, k);
  assert.equal(at(0).trees.size, 0);
  assert.equal(at(0).windows, 0);
  assert.equal(at(2).trees.get(0).edges.length, 1);
  assert.equal(at(2).windows, 0);
  assert.equal(at(3).windows, 1);
  assert.equal(at(3).lastWindow, null);
  assert.equal(at(5).lastWindow, EVENTS[4]);
  assert.equal(at(5).trees.get(0).edges.length, 1);
  assert.equal(at(6).trees.get(0).edges.length, 3);
  assert.equal(at(7).solution, null);
  assert.deepEqual(at(8).solution, [[0, 0], [9, 9]]);
  assert.equal(at(8).done, null);
  assert.equal(at(9).done, EVENTS[8]);
  // Past the end is the whole run; the view keeps the run's id and every event for the scrubber.
  const all = at(1000);
  assert.equal(all.windows, run.windows);
  assert.equal(all.trees.get(0).edges.length, run.trees.get(0).edges.length);
  assert.equal(all.id, 'r1');
  assert.equal(all.events.length, EVENTS.length);
});

test('runAt leaves the live run as it was', () => {
  const run = liveRun();
  runAt(run, 9);
  runAt(run, 9);
  assert.equal(run.trees.get(0).edges.length, 3);
  assert.equal(run.windows, 3);
});

test('currentProblem: the built-in map by name, the map info\'s problem underneath', () => {
  state.mapInfo = { problem: { map: 'bugtrap', model: 'unicycle', start: [1, 1, 0], goal: [9, 9], goal_radius: 0.5,
                               time_limit_s: 5, params: { window_s: 1.5, beta: 2 } } };
  Object.assign(state.scenario, { seed: 3, params: { window_s: 2.5 } });
  assert.deepEqual(currentProblem(), {
    map: 'bugtrap', model: 'unicycle', start: [1, 1, 0], goal: [9, 9], goal_radius: 0.5, time_limit_s: 5,
    planner: 'bowconnect', seed: 3, params: { window_s: 2.5, beta: 2, deterministic: false },
  });
});

test('currentProblem: an edited map goes inline, the scenario overrides, paused when asked', () => {
  state.mapInfo = { problem: { map: 'bugtrap', model: 'unicycle', start: [1, 1, 0], goal: [9, 9], params: {} } };
  Object.assign(state.scenario, {
    customMap: CUSTOM, model: 'bicycle', planner: 'bow', start: [2, 2, 1], goal: [8, 8], goalRadius: 0.3,
    deterministic: true, paused: true, params: { deterministic: false, beta: 1 },
  });
  const p = currentProblem();
  assert.deepEqual(p.map, CUSTOM);
  assert.equal(p.model, 'bicycle');
  assert.equal(p.planner, 'bow');
  assert.deepEqual(p.start, [2, 2, 1]);
  assert.deepEqual(p.goal, [8, 8]);
  assert.equal(p.goal_radius, 0.3);
  assert.equal(p.paused, true);
  // The checkbox decides determinism, whatever the parameter table holds.
  assert.deepEqual(p.params, { beta: 1, deterministic: true });
});

test('currentProblem works before the map info has arrived', () => {
  assert.deepEqual(currentProblem(), { map: 'bugtrap', planner: 'bowconnect', seed: 1, params: { deterministic: false } });
});

test('a scenario document applies back to the same scenario', () => {
  Object.assign(state.scenario, { map: 'maze', seed: 9, params: { window_s: 2 }, customMap: CUSTOM, start: [1, 2, 0] });
  const doc = JSON.parse(JSON.stringify(scenarioDocument()));
  assert.equal(doc.format, 'bowconnect-studio-scenario');
  assert.equal(doc.version, 1);
  assert.deepEqual(doc.problem, JSON.parse(JSON.stringify(currentProblem())));
  const before = structuredClone(state.scenario);
  state.scenario = fresh();
  applyScenarioDocument(doc);
  assert.deepEqual(state.scenario, before);
  // The applied params are a copy: editing them leaves the document alone.
  state.scenario.params.window_s = 5;
  assert.equal(doc.scenario.params.window_s, 2);
});

test('a scenario document fills missing fields from the current scenario', () => {
  applyScenarioDocument({ format: 'bowconnect-studio-scenario', scenario: { map: 'forest' } });
  assert.deepEqual(state.scenario, { ...DEFAULTS, map: 'forest' });
});

test('applyScenarioDocument refuses what is not a saved scenario, with its message', () => {
  const message = 'not a saved studio scenario (expected {"format": "bowconnect-studio-scenario", ...})';
  for (const doc of [null, undefined, 3, {}, { format: 'bowconnect-studio-scenario' },
                     { format: 'bowconnect-studio-scenario', scenario: null },
                     { format: 'bowconnect-studio-scenario', scenario: 'maze' },
                     { format: 'bowconnect-studio-scenario', scenario: [] },
                     { format: 'something-else', scenario: {} }]) {
    assert.throws(() => applyScenarioDocument(doc), { message }, JSON.stringify(doc));
  }
  assert.deepEqual(state.scenario, DEFAULTS);
});
