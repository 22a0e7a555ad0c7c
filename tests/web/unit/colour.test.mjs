// colour.js: the ramp shared with the server's pictures (planner/render/image.cpp).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { ramp, rampCss } from '../../../web/src/colour.js';

// The C++ ramp's stops, at t = 0, 1/4, 1/2, 3/4, 1.
const STOPS = [[40, 70, 200], [30, 170, 210], [60, 180, 75], [240, 200, 40], [215, 40, 40]];

test('the endpoints and the stops between them', () => {
  STOPS.forEach((c, i) => assert.deepEqual(ramp(i / 4), c, `t = ${i / 4}`));
});

test('linear between stops, rounded to integers', () => {
  assert.deepEqual(ramp(0.125), [35, 120, 205]);
  assert.deepEqual(ramp(0.875), [228, 120, 40]);
  assert.deepEqual(ramp(0.1), [36, 110, 204]);
});

test('clamped outside [0, 1]', () => {
  assert.deepEqual(ramp(-3), STOPS[0]);
  assert.deepEqual(ramp(7), STOPS[4]);
  assert.deepEqual(ramp(-Infinity), STOPS[0]);
  assert.deepEqual(ramp(Infinity), STOPS[4]);
});

test('NaN is drawn as the low end rather than throwing', () => {
  assert.deepEqual(ramp(NaN), STOPS[0]);
});

test('rampCss', () => {
  assert.equal(rampCss(0), 'rgb(40,70,200)');
  assert.equal(rampCss(1), 'rgb(215,40,40)');
});
