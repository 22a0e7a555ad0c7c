// gp_view.js: the maps' pixels, where candidates land, the caption; and drawGp itself on
// recording stubs of the canvases.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { gpPixels, candidatePixel, gpCaption, drawGp, axisLabels, valueRange } from '../../../web/src/gp_view.js';
import { ramp } from '../../../web/src/colour.js';

const pixel = (data, n, row, col) => [...data.slice((row * n + col) * 4, (row * n + col) * 4 + 4)];

test('each map is scaled to its own range and drawn upwards', () => {
  // Grid rows are the second dimension from 0 up; image rows count from the top.
  const data = gpPixels([10, 20, 30, 40], 2);
  assert.equal(data.length, 16);
  assert.deepEqual(pixel(data, 2, 1, 0), [...ramp(0), 255]);
  assert.deepEqual(pixel(data, 2, 1, 1), [...ramp(1 / 3), 255]);
  assert.deepEqual(pixel(data, 2, 0, 0), [...ramp(2 / 3), 255]);
  assert.deepEqual(pixel(data, 2, 0, 1), [...ramp(1), 255]);
});

test('a flat map is drawn in the middle of the ramp', () => {
  const data = gpPixels([5, 5, 5, 5, 5, 5, 5, 5, 5], 3);
  for (let k = 0; k < 9; k++) assert.deepEqual(pixel(data, 3, Math.floor(k / 3), k % 3), [...ramp(0.5), 255]);
});

test('candidates land on their two sampled dimensions, y upwards', () => {
  const c = { z: [0.9, 0.25, 0.5, 0.75] };
  assert.deepEqual(candidatePixel(c, [1, 3], 200, 100), [50, 25]);
  assert.deepEqual(candidatePixel(c, [0, 2], 100, 100), [90, 50]);
});

const WINDOW = {
  worker: 1, direction: 'backward', t: 1.23456, chosen: 1,
  candidates: [{ z: [0, 0], feasible: false }, { z: [0.5, 1], feasible: true }],
  grid: { size: 2, dims: [0, 1], reward_mean: [0, 1, 2, 3], reward_sigma: [1, 1, 1, 1], p_feasible: [0, 0, 1, 1], acquisition: [3, 2, 1, 0] },
};

const UNICYCLE = { name: 'unicycle', control_names: ['v_cmd', 'omega_cmd'], control_units: ['m/s', 'rad/s'],
                   control_lower: [0, -1], control_upper: [1.5, 1] };

test('the caption names the worker, the candidates and the chosen one with its controls', () => {
  assert.equal(gpCaption(WINDOW), 'worker 1 (backward), 2 candidates, chosen #1, t = 1.235 s');
  assert.equal(gpCaption({ ...WINDOW, chosen: -1 }), 'worker 1 (backward), 2 candidates, chosen none feasible, t = 1.235 s');
  const w = { ...WINDOW, candidates: [WINDOW.candidates[0], { ...WINDOW.candidates[1], control: [0.8254, -0.2], reward: 12.345 }] };
  assert.equal(gpCaption(w, UNICYCLE), 'worker 1 (backward), 2 candidates, chosen #1: v_cmd 0.83 m/s, omega_cmd -0.20 rad/s, reward 12.3, t = 1.235 s');
});

test('the axes are the two sampled controls with their units and bounds; each map has its range', () => {
  assert.deepEqual(axisLabels([1, 0], UNICYCLE), [{ name: 'omega_cmd (rad/s)', lo: -1, hi: 1 }, { name: 'v_cmd (m/s)', lo: 0, hi: 1.5 }]);
  assert.deepEqual(axisLabels([0, 1], undefined), [{ name: 'control 0', lo: 0, hi: 1 }, { name: 'control 1', lo: 0, hi: 1 }]);
  assert.deepEqual(valueRange([3, -1, 2]), [-1, 3]);
});

// A 2-D context that logs what is drawn.
function recorder(log) {
  return new Proxy({}, {
    get: (o, k) => (k in o ? o[k] : k === 'createImageData' ? (w, h) => ({ data: new Uint8ClampedArray(w * h * 4) })
      : (...args) => log.push([k, ...args.map((a) => (a?.data ? [...a.data] : a))])),
    set: (o, k, v) => { o[k] = v; if (k !== 'imageSmoothingEnabled') log.push([k, v]); return true; },
  });
}

test('drawGp paints the four maps with their candidates and sets the caption', () => {
  const logs = {};
  globalThis.document = {
    getElementById: (id) => ({ width: 100, height: 100, getContext: () => recorder((logs[id] = [])) }),
  };
  const offscreen = [];
  globalThis.OffscreenCanvas = class { constructor(w, h) { this.log = []; offscreen.push(this); } getContext() { return recorder(this.log); } };
  try {
    const caption = {};
    drawGp(WINDOW, caption);
    assert.equal(caption.textContent, gpCaption(WINDOW));
    assert.deepEqual(Object.keys(logs), ['gp-reward_mean', 'gp-reward_sigma', 'gp-p_feasible', 'gp-acquisition']);
    assert.deepEqual(offscreen[3].log, [['putImageData', [...gpPixels(WINDOW.grid.acquisition, 2)], 0, 0]]);
    const arcs = logs['gp-acquisition'].filter(([k]) => k === 'arc').map(([, x, y, r]) => [x, y, r]);
    // Each candidate a dot; the chosen one ringed too.
    assert.deepEqual(arcs, [[0, 100, 3], [50, 0, 3], [50, 0, 6]]);
    const fills = logs['gp-acquisition'].filter(([k]) => k === 'fillStyle').map(([, v]) => v);
    assert.deepEqual(fills, ['#000', '#fff']);
  } finally {
    delete globalThis.document;
    delete globalThis.OffscreenCanvas;
  }
});

test('drawGp ignores a window without a grid', () => {
  const caption = { textContent: 'before' };
  drawGp({ ...WINDOW, grid: undefined }, caption);
  drawGp(null, caption);
  assert.equal(caption.textContent, 'before');
});
