// export.js: the CSV of a trajectory, and the downloads, through minimal stubs of the DOM
// (an anchor that records its click), URL.createObjectURL and setTimeout.
import { test as nodeTest } from 'node:test';
import assert from 'node:assert/strict';
import { trajectoryCsv, download, exportTrajectoryJson, exportTrajectoryCsv, exportTree, exportPng } from '../../../web/src/export.js';

const TRAJ = {
  model: 'unicycle', dt: 0.1,
  states: [[0, 0, 0, 0, 0], [0.05, 0, 0, 1, 0.5], [0.15, 0.01, 0.05, 1, 0.5]],
  controls: [[1, 0.5], [1, -0.25]],
};
const UNICYCLE = { state_names: ['x', 'y', 'theta', 'v', 'omega'], control_names: ['v_cmd', 'omega_cmd'] };

nodeTest('CSV: a header of t, states and controls, then one row per state', () => {
  assert.equal(trajectoryCsv(TRAJ, UNICYCLE.state_names, UNICYCLE.control_names),
    't,x,y,theta,v,omega,v_cmd,omega_cmd\n' +
    '0.000,0,0,0,0,0,1,0.5\n' +
    '0.100,0.05,0,0,1,0.5,1,-0.25\n' +
    // The last state has no control after it: its control cells stay empty.
    '0.200,0.15,0.01,0.05,1,0.5,,\n');
});

nodeTest('CSV: every row has as many cells as the header', () => {
  const rows = trajectoryCsv(TRAJ, UNICYCLE.state_names, UNICYCLE.control_names).trimEnd().split('\n');
  assert.equal(rows.length, TRAJ.states.length + 1);
  for (const r of rows) assert.equal(r.split(',').length, 8, r);
});

nodeTest('CSV: times are k * dt to the millisecond', () => {
  const traj = { dt: 0.05, states: Array.from({ length: 4 }, () => [0]), controls: [] };
  assert.deepEqual(trajectoryCsv(traj, ['x'], ['u']).trimEnd().split('\n').map((r) => r.split(',')[0]),
    ['t', '0.000', '0.050', '0.100', '0.150']);
});

// Download tests run with the stubs in place, restored after (a wrapper rather than
// beforeEach/afterEach, whose top-level behaviour Node 18 does not promise).
let clicks, revoked;
const test = (name, fn) => nodeTest(name, async () => {
  clicks = [];
  revoked = [];
  const saved = { createObjectURL: URL.createObjectURL, revokeObjectURL: URL.revokeObjectURL, setTimeout: globalThis.setTimeout, fetch: globalThis.fetch };
  const blobs = new Map();
  URL.createObjectURL = (blob) => { const url = `blob:test/${blobs.size}`; blobs.set(url, blob); return url; };
  URL.revokeObjectURL = (url) => revoked.push(url);
  // The revocation is deferred; run it at once so the test sees it.
  globalThis.setTimeout = (f) => f();
  globalThis.document = {
    body: { append: (a) => { a.attached = true; } },
    createElement: (tag) => ({
      tag, attached: false,
      click() { clicks.push({ tag: this.tag, name: this.download, blob: blobs.get(this.href), attached: this.attached }); },
      remove() { this.attached = false; },
    }),
  };
  try {
    await fn();
  } finally {
    Object.assign(URL, { createObjectURL: saved.createObjectURL, revokeObjectURL: saved.revokeObjectURL });
    globalThis.setTimeout = saved.setTimeout;
    delete globalThis.document;
    globalThis.fetch = saved.fetch;
  }
});

test('download clicks an attached anchor named for the file, then revokes its URL', () => {
  const blob = new Blob(['hi']);
  download('a.txt', blob);
  assert.deepEqual(clicks, [{ tag: 'a', name: 'a.txt', blob, attached: true }]);
  assert.deepEqual(revoked, ['blob:test/0']);
});

test('the trajectory as JSON and as CSV', async () => {
  exportTrajectoryJson(TRAJ, 'r7');
  exportTrajectoryCsv(TRAJ, 'r7', UNICYCLE);
  assert.deepEqual(clicks.map((c) => [c.name, c.blob.type]), [['trajectory-r7.json', 'application/json'], ['trajectory-r7.csv', 'text/csv']]);
  assert.deepEqual(JSON.parse(await clicks[0].blob.text()), TRAJ);
  assert.equal(await clicks[1].blob.text(), trajectoryCsv(TRAJ, UNICYCLE.state_names, UNICYCLE.control_names));
});

test('the tree comes from the run\'s tree endpoint', async () => {
  const asked = [];
  globalThis.fetch = async (path) => { asked.push(path); return new Response('{"trees":[]}'); };
  await exportTree('r9');
  assert.deepEqual(asked, ['/api/runs/r9/tree']);
  assert.equal(clicks[0].name, 'tree-r9.json');
  assert.equal(await clicks[0].blob.text(), '{"trees":[]}');
});

test('the PNG is the canvas\'s blob', () => {
  const blob = new Blob(['png']);
  const types = [];
  exportPng({ toBlob: (f, type) => { types.push(type); f(blob); } }, 'bugtrap-r1');
  assert.deepEqual(types, ['image/png']);
  assert.deepEqual(clicks.map((c) => [c.name, c.blob]), [['bugtrap-r1.png', blob]]);
});
