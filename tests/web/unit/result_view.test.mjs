// result_view.js: a run's answer for people, each metric once with its unit.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { resultLines } from '../../../web/src/result_view.js';

test('metrics are rounded for people, with units; unsolved runs show only the time', () => {
  const done = { solved: true, planning_time_s: 0.0123456,
                 trajectory: { metrics: { length_m: 38.400000000000006, duration_s: 41.7, avg_speed: 0.9209, avg_jerk: 0.01234, min_clearance_m: 0.315 } } };
  assert.deepEqual(resultLines(done), [['planning time', '0.012 s'], ['length', '38.4 m'], ['duration', '41.7 s'],
                                       ['mean speed', '0.92 m/s'], ['min clearance', '0.32 m'], ['mean jerk', '0.01 m/s³']]);
  assert.deepEqual(resultLines({ solved: false, planning_time_s: 5, message: 'time limit' }), [['planning time', '5.000 s']]);
  assert.deepEqual(resultLines(null), []);
});
