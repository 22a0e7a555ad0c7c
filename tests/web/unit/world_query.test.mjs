// The studio's own look at a planar map: what is under a point, and whether the robot fits.
import test from 'node:test';
import assert from 'node:assert/strict';
import { inside, signedDistance, obstacleAt, blockedReason } from '../../../web/src/world_query.js';

const rect = { type: 'rect', min: [0, 0], max: [2, 1] };
const circle = { type: 'circle', center: [5, 5], radius: 1 };
const tri = { type: 'polygon', points: [[0, 4], [2, 4], [1, 6]] };

test('inside and signed distance for each obstacle type', () => {
  assert.equal(inside(rect, [1, 0.5]), true);
  assert.equal(inside(rect, [2.1, 0.5]), false);
  assert.equal(signedDistance(rect, [1, 0.5]), -0.5);
  assert.equal(signedDistance(rect, [3, 2]), Math.SQRT2);
  assert.equal(signedDistance(circle, [5, 7]), 1);
  assert.equal(inside(tri, [1, 5]), true);
  assert.equal(inside(tri, [0.2, 5.5]), false);
  assert.ok(Math.abs(signedDistance(tri, [1, 3]) - 1) < 1e-12);
  assert.ok(signedDistance(tri, [1, 4.5]) < 0);
});

test('obstacleAt returns the topmost (last drawn) obstacle', () => {
  const map = { obstacles: [rect, { type: 'rect', min: [1, 0], max: [3, 1] }] };
  assert.equal(obstacleAt(map, [1.5, 0.5]), 1);
  assert.equal(obstacleAt(map, [0.5, 0.5]), 0);
  assert.equal(obstacleAt(map, [9, 9]), -1);
});

test('blockedReason: edges, obstacles and occupancy cells, within the robot radius', () => {
  const map = { bounds: { min: [0, 0], max: [10, 10] }, obstacles: [circle],
                occupancy: { resolution: 1, origin: [0, 0], width: 10, height: 10, runs: [0, 1, 99] } };  // top-left cell
  assert.equal(blockedReason(map, [5, 2.5], 0.3), null);
  assert.equal(blockedReason(map, [5, 6.2], 0.3), 'in or too close to a circle');
  assert.equal(blockedReason(map, [0.2, 3], 0.3), 'too close to the edge of the map');
  assert.equal(blockedReason(map, [1.2, 9.5], 0.3), 'in or too close to occupied cells');
  assert.equal(blockedReason(map, [1.4, 9.5], 0.3), null);
  assert.equal(blockedReason({ ...map, occupancy: 'file.yaml' }, [1.2, 9.5], 0.3), null, 'a named file is the server\'s to judge');
});
