// plots.js: the series plotted over time. (Importing plots.js loads web/vendor/uPlot.esm.js,
// which scripts/build copies from npm.) Drawing needs a real DOM for uPlot: the browser
// test covers it; here only the empty case, which must clear the panel and draw nothing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { series, drawPlots } from '../../../web/src/plots.js';

// Positions on x = (k dt)^3: the third difference is 6 dt^3, so the jerk is 6 everywhere.
// dt = 0.5 keeps every number exact in binary.
const cubic = (n, state) => Array.from({ length: n }, (_, k) => state((k * 0.5) ** 3, k));

test('unicycle: time, |v|, yaw rate and jerk', () => {
  const traj = { model: 'unicycle', dt: 0.5, states: cubic(5, (x, k) => [x, 0, 0, k % 2 ? -1 : 2, 0.1 * k]) };
  const s = series(traj);
  assert.deepEqual(s.t, [0, 0.5, 1, 1.5, 2]);
  assert.deepEqual(s.speed, [2, 1, 2, 1, 2]);
  assert.deepEqual(s.turn, [0, 0.1, 0.2, 0.1 * 3, 0.4]);
  // The last three states have no third difference ahead of them.
  assert.deepEqual(s.jerk, [6, 6, null, null, null]);
  assert.equal(s.turnLabel, 'yaw rate (rad/s)');
});

test('bicycle: the turning state is the steering angle', () => {
  const s = series({ model: 'bicycle', dt: 0.1, states: [[0, 0, 0, 1, 0.3], [0.1, 0, 0, 1, -0.2]] });
  assert.deepEqual(s.turn, [0.3, -0.2]);
  assert.equal(s.turnLabel, 'steering angle (rad)');
  assert.deepEqual(s.jerk, [null, null]);
});

test('quadrotor: speed from (vx, vy, vz), yaw rate, jerk in 3-D', () => {
  // [x, y, z, yaw, vx, vy, vz, yaw_rate]; the cubic runs along z.
  const traj = { model: 'quadrotor', dt: 0.5, states: cubic(4, (z) => [1, 2, z, 0, 3, 4, 12, 0.25]) };
  const s = series(traj);
  assert.deepEqual(s.speed, [13, 13, 13, 13]);
  assert.deepEqual(s.turn, [0.25, 0.25, 0.25, 0.25]);
  assert.deepEqual(s.jerk, [6, null, null, null]);
  assert.equal(s.turnLabel, 'yaw rate (rad/s)');
});

test('planar jerk ignores the third state (theta), a quadrotor\'s counts z', () => {
  const states = cubic(4, (x) => [0, 0, x, 0, 0, 0, 0, 0]);
  assert.deepEqual(series({ model: 'unicycle', dt: 0.5, states }).jerk, [0, null, null, null]);
  assert.deepEqual(series({ model: 'quadrotor', dt: 0.5, states }).jerk, [6, null, null, null]);
});

test('drawPlots with no trajectory clears the panel and draws nothing', () => {
  const calls = [];
  const container = { replaceChildren: (...c) => calls.push(['replaceChildren', ...c]), append: (c) => calls.push(['append', c]) };
  drawPlots(container, null);
  drawPlots(container, { states: [] });
  assert.deepEqual(calls, [['replaceChildren'], ['replaceChildren']]);
});
