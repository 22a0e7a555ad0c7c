// Occupancy cells as the server takes them inline: run-length coding, painting, queries.
import test from 'node:test';
import assert from 'node:assert/strict';
import { decodeRuns, encodeRuns, blankLayer, cellAt, paintSegment, occupiedNear } from '../../../web/src/occupancy.js';

test('runs code cells free-first, and decode back', () => {
  assert.deepEqual(encodeRuns(Uint8Array.from([0, 0, 1, 1, 1, 0])), [2, 3, 1]);
  assert.deepEqual(encodeRuns(Uint8Array.from([1, 0])), [0, 1, 1]);
  assert.deepEqual(encodeRuns(Uint8Array.from([0, 0, 0])), [3]);
  const cells = Uint8Array.from({ length: 37 }, (_, i) => (i * 7) % 5 < 2 ? 1 : 0);
  assert.deepEqual(decodeRuns({ width: 37, height: 1, runs: encodeRuns(cells) }), cells);
  assert.throws(() => decodeRuns({ width: 2, height: 2, runs: [3] }), /cover 3 of 4 cells/);
});

test('a blank layer covers the bounds at a round resolution within the side cap', () => {
  const l = blankLayer({ min: [-5, 0], max: [15, 10] }, 400);
  assert.equal(l.resolution, 0.05);
  assert.deepEqual([l.width, l.height, l.origin], [400, 200, [-5, 0]]);
  assert.deepEqual(l.runs, [80000]);
  assert.equal(blankLayer({ min: [0, 0], max: [33, 1] }, 400).resolution, 0.1);  // 0.0825 -> 0.1
});

test('cells are addressed with row 0 at the top, as in ROS images', () => {
  const l = { resolution: 1, origin: [10, 20], width: 4, height: 3, runs: [12] };
  assert.deepEqual(cellAt(l, [10.5, 22.5]), { col: 0, row: 0 });
  assert.deepEqual(cellAt(l, [13.9, 20.1]), { col: 3, row: 2 });
  assert.equal(cellAt(l, [9.9, 21]), null);
  assert.equal(cellAt(l, [11, 23.1]), null);
});

test('a stroke paints the cells whose centres are within the brush of the segment', () => {
  const l = { resolution: 1, origin: [0, 0], width: 10, height: 10, runs: [100] };
  const cells = decodeRuns(l);
  // From (0.5, 5.5) to (9.5, 5.5), radius 0.4: exactly the row of centres at y = 5.5.
  assert.equal(paintSegment(l, cells, [0.5, 5.5], [9.5, 5.5], 0.4, 1), 10);
  for (let c = 0; c < 10; c++) assert.equal(cells[cellAt(l, [c + 0.5, 5.5]).row * 10 + c], 1);
  assert.equal(cells.reduce((a, b) => a + b, 0), 10);
  assert.equal(paintSegment(l, cells, [0.5, 5.5], [9.5, 5.5], 0.4, 1), 0, 'painting twice changes nothing');
  assert.equal(paintSegment(l, cells, [3.5, 5.5], [3.5, 5.5], 0.1, 0), 1, 'a dot erases one cell');
  assert.equal(paintSegment(l, cells, [-50, -50], [-40, -40], 1, 1), 0, 'off the layer is ignored');
});

test('occupiedNear: the robot disc against occupied squares and the outside', () => {
  const l = { resolution: 1, origin: [0, 0], width: 10, height: 10, runs: [100] };
  const cells = decodeRuns(l);
  paintSegment(l, cells, [5.5, 5.5], [5.5, 5.5], 0.1, 1);  // the square [5, 6] x [5, 6]
  assert.equal(occupiedNear(l, cells, [4.6, 5.5], 0.3), false);  // 0.4 from its left side
  assert.equal(occupiedNear(l, cells, [4.8, 5.5], 0.3), true);
  assert.equal(occupiedNear(l, cells, [6.3, 6.3], 0.4), false);  // corner at 0.42
  assert.equal(occupiedNear(l, cells, [6.3, 6.3], 0.45), true);
  assert.equal(occupiedNear(l, cells, [0.2, 2], 0.3), true, 'beyond the image is occupied');
});
