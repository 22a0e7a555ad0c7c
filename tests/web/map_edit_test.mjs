// Editing worlds in the studio, in chromium against a real server: painting and erasing
// occupancy (undoable, planned around), polygons, moving and resizing obstacles, uploading
// ROS maps (PGM and PNG) and JSON maps and planning in them, and start or goal placement
// refused where the robot does not fit.
//
//   node tests/web/map_edit_test.mjs SERVER_BINARY SOURCE_DIR
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { startServer, launchBrowser, suite, href, waitStatus } from './support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const { decodeRuns, cellAt } = await import(path.join(src, 'web/src/occupancy.js'));
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();
const { check, finish } = suite('map editing', browser, server);

// An empty 20 x 20 m world shared through the URL, start on the left, goal on the right.
const EMPTY = { dimension: 2, bounds: { min: [0, 0], max: [20, 20] }, obstacles: [] };
const emptyUrl = (obstacles = []) =>
  `${base}/?map=bugtrap&model=unicycle&deterministic=true&start=3,10,0&goal=17,10&custom=${encodeURIComponent(JSON.stringify({ ...EMPTY, obstacles }))}`;

// Mouse actions in world coordinates.
async function screenOf(page, [x, y]) {
  const r = await page.locator('#canvas').boundingBox();
  return [r.x + (x / 20) * r.width, r.y + ((20 - y) / 20) * r.height];
}
async function drag(page, from, to, { steps = 12, shift = false } = {}) {
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.move(...(await screenOf(page, from)));
  await page.mouse.down();
  await page.mouse.move(...(await screenOf(page, to)), { steps });
  await page.mouse.up();
  if (shift) await page.keyboard.up('Shift');
}
async function click(page, p) {
  await page.mouse.click(...(await screenOf(page, p)));
}
const customOf = async (page) => JSON.parse(new URL(await href(page)).searchParams.get('custom'));

async function planSolved(page) {
  assert.equal(await planOutcome(page), 'solved');
  return page.evaluate(async () => {
    const id = /run (\w+)/.exec(document.getElementById('status').textContent)[1];
    return (await (await fetch(`/api/runs/${id}`)).json()).trajectory;
  });
}
async function planOutcome(page) {
  // The last run's "solved" must not pass for this one's: wait for another run id.
  const before = await page.locator('#status').textContent();
  await page.click('#plan');
  await page.waitForFunction((b) => {
    const t = document.getElementById('status').textContent;
    return t !== b && /(solved|failed)$/.test(t);
  }, before, { timeout: 60000 });
  return /solved$/.test(await page.locator('#status').textContent()) ? 'solved' : 'failed';
}

await check('paints and erases occupancy, undoes a stroke, and plans through an erased door', async (page) => {
  await page.goto(emptyUrl());
  await waitStatus(page, /^ready$/);
  await page.selectOption('#tool', 'paint');
  await page.fill('#brush', '0.5');
  // A wall across x = 10, top to bottom: no way through.
  await drag(page, [10, 0.1], [10, 19.9], { steps: 40 });
  let layer = (await customOf(page)).occupancy;
  assert.ok(layer, 'no occupancy layer in the URL after painting');
  let cells = decodeRuns(layer);
  const at = (p) => { const c = cellAt(layer, p); return cells[c.row * layer.width + c.col]; };
  assert.equal(at([10, 8]), 1);
  assert.equal(at([10, 19.5]), 1);
  assert.equal(at([10.3, 8]), 1);
  assert.equal(at([10.7, 8]), 0);
  assert.equal(at([12, 8]), 0);
  // A second stroke, then undo takes back exactly that one.
  const painted = cells.reduce((a, b) => a + b, 0);
  await drag(page, [5, 5], [6, 5]);
  assert.ok(decodeRuns((await customOf(page)).occupancy).reduce((a, b) => a + b, 0) > painted);
  await page.click('#undo');
  assert.deepEqual((await customOf(page)).occupancy.runs, layer.runs);
  assert.equal(await planOutcome(page), 'failed');
  // Erase a door at y = 3: the path goes through it, and through no painted cell.
  await page.selectOption('#tool', 'erase');
  await page.fill('#brush', '1.2');
  await drag(page, [10, 3], [10.01, 3]);
  layer = (await customOf(page)).occupancy;
  cells = decodeRuns(layer);
  assert.equal(at([10, 3]), 0);
  assert.equal(at([10, 5]), 1);
  const result = await planSolved(page);
  for (const s of result.states) {
    const c = cellAt(layer, s);
    assert.ok(!c || !cells[c.row * layer.width + c.col], `state (${s[0]}, ${s[1]}) is in a painted cell`);
  }
  const crossing = result.states.filter((s) => Math.abs(s[0] - 10) < 0.3);
  assert.ok(crossing.length && crossing.every((s) => s[1] > 1.8 && s[1] < 4.2), 'the path does not go through the door');
});

await check('adds a polygon, moves and resizes obstacles', async (page) => {
  await page.goto(emptyUrl([{ type: 'rect', min: [8, 8], max: [10, 10] }, { type: 'circle', center: [14, 14], radius: 1 }]));
  await waitStatus(page, /^ready$/);
  await page.selectOption('#tool', 'polygon');
  for (const p of [[4, 14], [6, 14], [5, 17]]) await click(page, p);
  await page.keyboard.press('Enter');
  const poly = (await customOf(page)).obstacles[2];
  assert.equal(poly.type, 'polygon');
  assert.equal(poly.points.length, 3);
  assert.ok(Math.abs(poly.points[2][0] - 5) < 0.1 && Math.abs(poly.points[2][1] - 17) < 0.1, JSON.stringify(poly));
  // A click near the first vertex closes a polygon too.
  for (const p of [[1, 1], [3, 1], [2, 3], [1.02, 1.02]]) await click(page, p);
  assert.equal((await customOf(page)).obstacles.length, 4);
  await page.selectOption('#tool', 'move');
  await drag(page, [9, 9], [11, 12]);
  const moved = (await customOf(page)).obstacles[0];
  assert.ok(Math.abs(moved.min[0] - 10) < 0.1 && Math.abs(moved.min[1] - 11) < 0.1 && Math.abs(moved.max[0] - 12) < 0.1, JSON.stringify(moved));
  await page.selectOption('#tool', 'resize');
  await drag(page, [15, 14], [16.5, 14]);  // the circle's rim, out to radius 2.5
  assert.ok(Math.abs((await customOf(page)).obstacles[1].radius - 2.5) < 0.1);
  await drag(page, [12, 13], [13, 15]);     // the moved rectangle's top-right corner
  const grown = (await customOf(page)).obstacles[0];
  assert.ok(Math.abs(grown.max[0] - 13) < 0.1 && Math.abs(grown.max[1] - 15) < 0.1 && Math.abs(grown.min[0] - 10) < 0.1, JSON.stringify(grown));
  await page.click('#undo');
  assert.ok(Math.abs((await customOf(page)).obstacles[0].max[0] - 12) < 0.1);
  await planSolved(page);
});

await check('refuses a start or goal where the robot does not fit', async (page) => {
  await page.goto(emptyUrl([{ type: 'rect', min: [8, 8], max: [12, 12] }]));
  await waitStatus(page, /^ready$/);
  const before = new URL(await href(page)).searchParams.get('start');
  await click(page, [10, 10]);
  await waitStatus(page, /^start refused at \(\d+\.\d\d, \d+\.\d\d\): in or too close to a rect$/);
  assert.equal(new URL(await href(page)).searchParams.get('start'), before);
  await drag(page, [12.1, 10], [12.1, 10], { shift: true });
  await waitStatus(page, /^goal refused .*too close to a rect$/);
  await click(page, [0.1, 10]);
  await waitStatus(page, /too close to the edge of the map$/);
  await click(page, [4, 4]);
  await waitStatus(page, /^start placed$/);
  const start = new URL(await href(page)).searchParams.get('start').split(',').map(Number);
  assert.ok(Math.abs(start[0] - 4) < 0.1 && Math.abs(start[1] - 4) < 0.1 && start[2] === 0, String(start));
});

// Map files made here: a 20 x 20 m room (0.1 m pixels) split by a wall with one gap.
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'bowc-maps-'));
const W = 200, H = 200;
const grey = Buffer.alloc(W * H, 254);
for (let row = 0; row < H; row++) {
  const y = 20 - (row + 0.5) * 0.1;
  if (y > 14 && y < 17) continue;  // the gap
  for (let col = 98; col < 102; col++) grey[row * W + col] = 0;
}
fs.writeFileSync(path.join(dir, 'room.pgm'), Buffer.concat([Buffer.from(`P5\n# made by map_edit_test\n${W} ${H}\n255\n`), grey]));
fs.writeFileSync(path.join(dir, 'room.yaml'), 'image: room.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n');
// The same as an RGB PNG (zlib from node, CRC by hand): the browser decodes this one.
function png(width, height, rgbOf) {
  const crcTable = Array.from({ length: 256 }, (_, n) => { let c = n; for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1; return c >>> 0; });
  const crc = (b) => { let c = 0xffffffff; for (const x of b) c = crcTable[(c ^ x) & 255] ^ (c >>> 8); return (c ^ 0xffffffff) >>> 0; };
  const chunk = (type, data) => {
    const len = Buffer.alloc(4); len.writeUInt32BE(data.length);
    const body = Buffer.concat([Buffer.from(type), data]);
    const c = Buffer.alloc(4); c.writeUInt32BE(crc(body));
    return Buffer.concat([len, body, c]);
  };
  const raw = Buffer.alloc((3 * width + 1) * height);
  for (let r = 0; r < height; r++) for (let c = 0; c < width; c++) raw.set(rgbOf(r, c), r * (3 * width + 1) + 1 + 3 * c);
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0); ihdr.writeUInt32BE(height, 4); ihdr[8] = 8; ihdr[9] = 2;
  return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr), chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
}
fs.writeFileSync(path.join(dir, 'room.png'), png(W, H, (r, c) => (grey[r * W + c] ? [250, 252, 249] : [20, 0, 10])));
fs.writeFileSync(path.join(dir, 'room-png.yaml'), 'image: room.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n');
fs.writeFileSync(path.join(dir, 'bad.yaml'), 'image: room.pgm\nresolution: fine\norigin: [0, 0, 0]\n');
fs.writeFileSync(path.join(dir, 'box.json'), JSON.stringify({ dimension: 2, bounds: { min: [0, 0], max: [20, 20] }, obstacles: [{ type: 'circle', center: [10, 10], radius: 3 }] }));

for (const [yaml, image] of [['room.yaml', 'room.pgm'], ['room-png.yaml', 'room.png']]) {
  await check(`uploads a ROS map (${image}) and plans through its gap`, async (page) => {
    await page.goto(`${base}/?map=bugtrap&model=unicycle&deterministic=true`);
    await waitStatus(page, /^ready$/);
    await page.setInputFiles('#upload-map', [path.join(dir, yaml), path.join(dir, image)]);
    await waitStatus(page, /^map uploaded/);
    const map = await customOf(page);
    assert.deepEqual(map.bounds, { min: [0, 0], max: [20, 20] });
    assert.equal(map.occupancy.width, W);
    const cells = decodeRuns(map.occupancy);
    assert.equal(cells.reduce((a, b) => a + b, 0), 4 * (H - 30));  // the wall, less its 3 m gap
    await click(page, [4, 6]);
    await waitStatus(page, /^start placed$/);
    await drag(page, [16, 6], [16, 6], { shift: true });
    await waitStatus(page, /^goal placed$/);
    const result = await planSolved(page);
    const crossing = result.states.filter((s) => Math.abs(s[0] - 10) < 0.3);
    assert.ok(crossing.length && crossing.every((s) => s[1] > 14 && s[1] < 17), 'the path does not cross at the gap');
  });
}

// A ROS map among the server's own maps is edited through its cells.
const rosMaps = fs.mkdtempSync(path.join(os.tmpdir(), 'bowc-rosmaps-'));
for (const f of ['room.pgm', 'room.yaml']) fs.copyFileSync(path.join(dir, f), path.join(rosMaps, f));
fs.writeFileSync(path.join(rosMaps, 'room.problem.json'), JSON.stringify({
  map: 'room.yaml', model: 'unicycle', robot_radius: 0.3, start: [4, 6, 0], goal: [16, 6], goal_radius: 0.4, time_limit_s: 10 }));
const ros = await startServer(serverBin, src, ['--maps', rosMaps]);
await check('a built-in ROS map: start refused on its cells, painted and erased, planned in', async (page) => {
  await page.goto(`${ros.base}/?map=room&deterministic=true`);
  await waitStatus(page, /^ready$/);
  await click(page, [10, 6]);  // on the wall
  await waitStatus(page, /^start refused .*: in or too close to occupied cells$/);
  // Erase a second door low in the wall: the cells come from the server, then are edited.
  await page.selectOption('#tool', 'erase');
  await page.fill('#brush', '1');
  await drag(page, [10, 5], [10, 5.01]);
  const map = await customOf(page);
  assert.equal(map.occupancy.width, W, 'the edited map is not the built-in one\'s cells');
  const cells = decodeRuns(map.occupancy);
  assert.equal(cells.reduce((a, b) => a + b, 0) < 4 * (H - 30), true, 'nothing erased');
  const result = await planSolved(page);
  const crossing = result.states.filter((s) => Math.abs(s[0] - 10) < 0.3);
  assert.ok(crossing.length && crossing.every((s) => (s[1] > 14 && s[1] < 17) || (s[1] > 4 && s[1] < 6)), 'crossed the wall where it stands');
});

await check('uploads a JSON map, and refuses a bad YAML with its reason', async (page) => {
  await page.goto(`${base}/?map=bugtrap&model=unicycle`);
  await waitStatus(page, /^ready$/);
  await page.setInputFiles('#upload-map', [path.join(dir, 'bad.yaml'), path.join(dir, 'room.pgm')]);
  await waitStatus(page, /^upload refused: map YAML: "resolution" must be a number \(got "fine"\)$/);
  await page.setInputFiles('#upload-map', [path.join(dir, 'box.json')]);
  await waitStatus(page, /^map uploaded/);
  assert.deepEqual((await customOf(page)).obstacles, [{ type: 'circle', center: [10, 10], radius: 3 }]);
  await page.click('#revert');
  await page.waitForFunction(() => !new URL(location.href).searchParams.get('custom'));
});

ros.server.kill('SIGTERM');
await finish();
