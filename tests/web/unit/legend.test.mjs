// legend.js: the legend says what is drawn now, and its scale bar is a round length.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { legendItems, scaleBarMetres } from '../../../web/src/legend.js';
import { treeColour } from '../../../web/src/render.js';

test('the scale bar is a round length 60 to 150 pixels long', () => {
  for (const px of [0.5, 3, 7, 19, 40, 100, 310]) {
    const m = scaleBarMetres(px);
    assert.ok(m * px >= 60 && m * px <= 150, `${px} px/m: ${m} m`);
  }
});

test('items for what is drawn: the map, poses, each direction\'s trees by worker, the trajectory', () => {
  const scene = { builtInPicture: true, planar: true, start: [1, 1, 0], goal: [5, 5], goalRadius: 0.5, robotRadius: 0.3, footprint: true };
  assert.deepEqual(legendItems(scene, null, 0).map((i) => i.kind), ['swatch', 'swatch', 'dot', 'ring']);
  const trees = new Map([[0, { direction: 'forward', edges: [] }], [1, { direction: 'backward', edges: [] }], [2, { direction: 'forward', edges: [] }]]);
  const traj = { model: 'unicycle', states: [[0, 0, 0, 0.5, 0], [1, 0, 0, 1.25, 0]] };
  const items = legendItems(scene, { trees, connections: [], done: { trajectory: traj } }, 20);
  const forward = items.find((i) => i.label.startsWith('forward'));
  assert.equal(forward.label, 'forward trees, workers 0, 2');
  assert.deepEqual(forward.colours, [treeColour('forward', 0), treeColour('forward', 2)]);
  assert.equal(items.find((i) => i.label.startsWith('backward')).label, 'backward tree, worker 1');
  assert.equal(items.find((i) => i.kind === 'ramp').label, 'trajectory speed, 0 to 1.25 m/s');
  assert.ok(items.some((i) => i.label === 'robot (radius 0.30 m)'));
  assert.deepEqual(items.at(-1), { kind: 'scale', px: 100, label: '5 m' });
  // A live run's connection attempts and bridge; an edited map has no clearance bands.
  const live = legendItems({ ...scene, builtInPicture: false }, { trees: new Map(), connections: [{ accepted: true }], done: null }, 0);
  assert.deepEqual(live.map((i) => i.label), ['obstacle or occupied cell', 'start (line: heading)', 'goal (radius 0.50 m)', 'connection tried', 'bridge']);
});
