// The map editor's gestures on the scenario's inline map, and their undo history.
import test from 'node:test';
import assert from 'node:assert/strict';
import { state } from '../../../web/src/state.js';
import { editableMap, applyGesture, undo, redo, addPolygonPoint, finishPolygon, cancelPolygon,
         beginStroke, strokeTo, endStroke, replaceMap, placePose, canUndo, canRedo, clearHistory } from '../../../web/src/editor.js';
import { decodeRuns } from '../../../web/src/occupancy.js';

function fresh(obstacles = []) {
  state.scenario.customMap = null;
  state.mapInfo = { map: { dimension: 2, bounds: { min: [0, 0], max: [10, 10] }, obstacles } };
  while (undo()) { /* empty the history */ }
  state.scenario.customMap = null;
}

test('the built-in map is copied on first edit; image-only maps are not editable', () => {
  fresh([{ type: 'circle', center: [5, 5], radius: 1 }]);
  const m = editableMap();
  assert.deepEqual(m.obstacles, [{ type: 'circle', center: [5, 5], radius: 1 }]);
  m.obstacles[0].radius = 2;
  assert.equal(state.mapInfo.map.obstacles[0].radius, 1, 'the built-in map was edited in place');
  state.scenario.customMap = null;
  state.mapInfo = { map: { dimension: 2, bounds: m.bounds, obstacles: [], occupancy: 'intel.yaml' } };
  assert.equal(editableMap(), null);
  state.mapInfo = { map: null };
  assert.equal(editableMap(), null);
});

test('rect, circle, delete, move and resize gestures, each one undo step', () => {
  fresh();
  assert.equal(applyGesture('rect', [1, 1], [1.01, 3]), false, 'a sliver is no rectangle');
  assert.equal(applyGesture('rect', [3, 1], [1, 2]), true);
  assert.deepEqual(state.scenario.customMap.obstacles[0], { type: 'rect', min: [1, 1], max: [3, 2] });
  assert.equal(applyGesture('circle', [7, 7], [7, 8.5]), true);
  assert.equal(state.scenario.customMap.obstacles[1].radius, 1.5);
  assert.equal(applyGesture('move', [2, 1.5], [2.5, 2]), true);
  assert.deepEqual(state.scenario.customMap.obstacles[0], { type: 'rect', min: [1.5, 1.5], max: [3.5, 2.5] });
  assert.equal(applyGesture('move', [9, 1], [9.5, 1.5]), false, 'nothing under the press');
  // Resize: the rectangle's nearest corner follows; the circle's rim, grabbed from outside.
  assert.equal(applyGesture('resize', [3.4, 2.4], [4, 4]), true);
  assert.deepEqual(state.scenario.customMap.obstacles[0], { type: 'rect', min: [1.5, 1.5], max: [4, 4] });
  assert.equal(applyGesture('resize', [8.7, 7], [9, 7]), true);
  assert.equal(state.scenario.customMap.obstacles[1].radius, 2);
  assert.equal(applyGesture('delete', [7, 7], [7, 7]), true);
  assert.equal(state.scenario.customMap.obstacles.length, 1);
  assert.equal(undo(), true);
  assert.equal(state.scenario.customMap.obstacles[1].radius, 2);
  assert.equal(undo(), true);
  assert.equal(state.scenario.customMap.obstacles[1].radius, 1.5);
  assert.equal(redo(), true);
  assert.equal(state.scenario.customMap.obstacles[1].radius, 2);
});

test('polygons close near their first vertex, drop repeated clicks and refuse no area', () => {
  fresh();
  cancelPolygon();
  for (const p of [[1, 1], [3, 1], [3, 1.001], [2, 3]]) assert.equal(addPolygonPoint(p, 0.2), false);
  assert.equal(addPolygonPoint([1.05, 1.05], 0.2), true);
  assert.deepEqual(state.scenario.customMap.obstacles[0], { type: 'polygon', points: [[1, 1], [3, 1], [2, 3]] });
  for (const p of [[5, 5], [6, 6], [7, 7]]) addPolygonPoint(p, 0.2);
  assert.equal(finishPolygon(), false, 'collinear points');
  addPolygonPoint([5, 5], 0.2);
  assert.equal(finishPolygon(), false, 'one vertex');
  assert.equal(state.scenario.customMap.obstacles.length, 1);
});

test('a paint stroke makes a layer, is one undo step, and an empty stroke changes nothing', () => {
  fresh();
  assert.equal(beginStroke(), true);
  strokeTo([2, 2], [8, 2], 0.3, 1);
  assert.equal(endStroke(), true);
  const layer = state.scenario.customMap.occupancy;
  assert.equal(layer.resolution, 0.05);
  const painted = decodeRuns(layer).reduce((a, b) => a + b, 0);
  // A 6 x 0.6 m band with round ends: 3.88 m^2, 1553 cells of 0.05 m.
  assert.ok(Math.abs(painted - 1553) < 40, `painted ${painted} cells`);
  beginStroke();
  strokeTo([5, 8], [5, 8], 0.3, 0);  // erasing free cells
  assert.equal(endStroke(), false);
  assert.deepEqual(state.scenario.customMap.occupancy, layer);
  // The first edit undoes back to the built-in map itself (no copy left in the link).
  assert.equal(undo(), true);
  assert.equal(state.scenario.customMap, null);
  replaceMap({ dimension: 2, bounds: { min: [0, 0], max: [1, 1] }, obstacles: [] });
  assert.equal(undo(), true, 'an upload is undoable');
  assert.equal(state.scenario.customMap, null);
});

test('placing the start and the goal is undoable; a new map starts a new history', () => {
  fresh();
  Object.assign(state.scenario, { start: [1, 1, 0], goal: [9, 9], goalRadius: null });
  placePose('start', [2, 3, 0.5]);
  placePose('goal', [7, 7], 0.8);
  assert.equal(applyGesture('rect', [4, 4], [5, 5]), true);
  assert.equal(canUndo(), true);
  assert.equal(canRedo(), false);
  undo();
  assert.equal(state.scenario.customMap, null);
  undo();
  assert.deepEqual([state.scenario.goal, state.scenario.goalRadius], [[9, 9], null]);
  undo();
  assert.deepEqual(state.scenario.start, [1, 1, 0]);
  assert.equal(canUndo(), false);
  assert.equal(canRedo(), true);
  redo();
  assert.deepEqual(state.scenario.start, [2, 3, 0.5]);
  clearHistory();
  assert.equal(canUndo(), false);
  assert.equal(canRedo(), false);
  assert.equal(undo(), false);
  // A gesture that changes nothing leaves no copy of the built-in map behind.
  assert.equal(applyGesture('move', [9, 1], [9.5, 1.5]), false);
  assert.equal(state.scenario.customMap, null);
});
