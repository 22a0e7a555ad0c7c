// captions.js: the sentence the replay shows for each event type.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { caption } from '../../../web/src/captions.js';

test('run', () => {
  assert.equal(caption({ type: 'run', planner: 'bowconnect', model: 'unicycle', seed: 4, time_limit_s: 10 }),
    'The run starts: bowconnect with the unicycle model, seed 4, 10 s allowed.');
});

test('tree counts the states of every edge, and names the direction', () => {
  assert.equal(caption({ type: 'tree', worker: 2, direction: 'forward', edges: [{ points: [[0, 0], [1, 1]] }, { points: [[2, 2]] }] }),
    'worker 2 (forward, from the start) adds 3 states to its tree: the committed start of the best rollout.');
  assert.match(caption({ type: 'tree', worker: 1, direction: 'backward', edges: [] }),
    /^worker 1 \(backward, from the goal\) adds 0 states/);
});

test('window counts candidates, acquired and feasible ones, and names the chosen one', () => {
  const candidates = [
    { feasible: true, acquired: true }, { feasible: true, acquired: false },
    { feasible: true, acquired: false }, { feasible: false, acquired: false },
  ];
  assert.equal(caption({ type: 'window', worker: 0, direction: 'forward', candidates, chosen: 2 }),
    'worker 0 (forward, from the start) plans a window: 4 controls rolled out (1 chosen by the acquisition, ' +
    'the rest at random), 3 stay clear of obstacles; #2 makes the most progress among them. ' +
    "The constraint GP's P(feasible) steers the next samples away from walls.");
});

test('window whose aimed control was committed at once, and one where it was only the first sample', () => {
  assert.equal(caption({ type: 'window', worker: 0, direction: 'forward', candidates: [{ feasible: true, acquired: false, aimed: true }], chosen: 0 }),
    'worker 0 (forward, from the start) plans a window: the control aimed straight along the cost-to-go field stays ' +
    'clear and gains enough, so it is committed at once, without the GPs.');
  const candidates = [{ feasible: false, acquired: false, aimed: true }, { feasible: true, acquired: false }, { feasible: true, acquired: true }];
  assert.match(caption({ type: 'window', worker: 0, direction: 'forward', candidates, chosen: 2 }),
    /3 controls rolled out \(the first aimed along the field, 1 chosen by the acquisition, the rest at random\), 2 stay clear/);
});

test('window with nothing feasible', () => {
  assert.match(caption({ type: 'window', worker: 1, direction: 'backward', candidates: [{ feasible: false, acquired: false }], chosen: -1 }),
    /1 controls rolled out \(0 chosen by the acquisition, the rest at random\), 0 stay clear of obstacles; none is feasible, so nothing is added\.$/);
});

test('connection: accepted, unsolved bridge (bridge_error null), refused bridge', () => {
  const base = { type: 'connection', forward_worker: 0, backward_worker: 3 };
  assert.equal(caption({ ...base, accepted: true, bridge_error: 0.001 }),
    'A bridge joins forward worker 0 and backward worker 3: the trees meet.');
  assert.equal(caption({ ...base, accepted: false, bridge_error: null }),
    'Forward worker 0 and backward worker 3 come close; no bridge between them could be solved.');
  assert.equal(caption({ ...base, accepted: false, bridge_error: 0.02 }),
    'Forward worker 0 and backward worker 3 come close; the bridge was solved but collides or was refused.');
});

test('solution, notice, error', () => {
  assert.equal(caption({ type: 'solution', positions: [[0, 0], [1, 0], [2, 0]] }),
    'A solution: 3 states, replayed from the start and checked before it is returned.');
  assert.equal(caption({ type: 'notice', message: 'paused' }), 'paused');
  assert.equal(caption({ type: 'error', message: 'boom' }), 'The run failed: boom');
});

test('done, solved or not', () => {
  assert.equal(caption({ type: 'done', solved: true, planning_time_s: 1.23456 }), 'Done: solved in 1.235 s.');
  assert.equal(caption({ type: 'done', solved: false, message: 'time limit reached' }),
    'Done without a solution: time limit reached');
});

test('no event, or an unknown type, has no caption', () => {
  assert.equal(caption(null), '');
  assert.equal(caption(undefined), '');
  assert.equal(caption({ type: 'heartbeat' }), '');
});
