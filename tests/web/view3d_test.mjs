// The studio's 3-D view (three.js) in a real browser against a real server: a 3-D map shows
// it (bounds, obstacles, mesh obstacles fetched from the server) and a 2-D map hides it; a
// quadrotor plan puts its trees and trajectory in it; dragging orbits the camera; and trees
// grow by appending, not by redrawing what they have.
//
//   node tests/web/view3d_test.mjs SERVER_BINARY SOURCE_DIR
import assert from 'node:assert/strict';
import { startServer, launchBrowser, suite, href, waitStatus, statusOf, screenshotPixels } from './support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const { server, base } = await startServer(serverBin, src);
// Without a GPU, WebGL runs on SwiftShader, which this chromium offers only when asked.
const browser = await launchBrowser(['--use-angle=swiftshader', '--enable-unsafe-swiftshader']);
const { check, finish } = suite('studio 3-D view', browser, server);
const status = statusOf;
const stats = (page) => page.evaluate(() => window.__bowcView3d.stats());
const canvas3d = (page) => page.locator('[data-testid="view-3d"] canvas');

// The 3-D view as it is on screen (what the compositor shows, not what WebGL was asked for).
const shot = (page) => screenshotPixels(page, canvas3d(page));
function describe(px) {
  const colours = new Set();
  let ink = 0, blue = 0, orange = 0;
  for (let i = 0; i < px.length; i += 4) {
    const [r, g, b] = [px[i], px[i + 1], px[i + 2]];
    colours.add(`${r >> 3},${g >> 3},${b >> 3}`);
    if (r < 235 || g < 235 || b < 235) ink++;
    if (b > r + 40 && b > g + 10) blue++;          // the forward tree
    if (r > b + 60 && g > b + 20 && r > g) orange++;  // the backward tree (and fast stretches of the trajectory)
  }
  return { colours: colours.size, ink: ink / (px.length / 4), blue, orange };
}
function difference(a, b) {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) n++;
  return n / (a.length / 4);
}

await check('a 3-D map renders', async (page) => {
  await page.goto(`${base}/?map=quad-2`);
  await waitStatus(page, /^ready$/);
  assert.equal(await page.getByTestId('view-3d').isVisible(), true, 'the 3-D view is hidden');
  assert.equal(await page.getByTestId('map-canvas').count(), 1);
  const s = await stats(page);
  assert.equal(s.ready, true);
  assert.equal(s.obstacles, 6);
  const d = describe(await shot(page));
  assert.ok(d.colours > 30, `the 3-D view is nearly flat (${d.colours} colours)`);
  assert.ok(d.ink > 0.05, `the 3-D view is nearly blank (${(d.ink * 100).toFixed(1)} % drawn)`);
});

await check('mesh obstacles (STL, OBJ) come from the server; a 2-D map hides the view', async (page) => {
  await page.goto(`${base}/?map=quad-1`);
  await waitStatus(page, /^ready$/);
  assert.equal((await stats(page)).meshes, 1);
  await page.selectOption('#map', 'quad-3');
  await page.waitForFunction(() => window.__bowcView3d.stats().ready && window.__bowcView3d.stats().meshes === 2);
  assert.ok((await stats(page)).obstacles > 90);
  assert.ok(describe(await shot(page)).colours > 30);
  await page.selectOption('#map', 'forest');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('map') === 'forest');
  assert.equal(await page.getByTestId('view-3d').isVisible(), false, 'the 3-D view shows for a 2-D map');
  assert.equal(await page.getByTestId('map-canvas').isVisible(), true);
});

await check('a quadrotor plan draws its trees and trajectory in 3-D; dragging orbits', async (page) => {
  // Both trees from the first window (stagger_windows 0): a plan this short is otherwise over
  // before the second worker starts. Without guided_streak: with it the forward tree of so
  // open a world is little more than the trajectory, which is drawn over it.
  await page.goto(`${base}/?map=quad-2&seed=1&deterministic=true&p.stagger_windows=0&p.guided_streak=0`);
  await waitStatus(page, /^ready$/);
  const before = describe(await shot(page));
  await page.click('#plan');
  await waitStatus(page, /solved$/, 120000);
  await page.waitForFunction(() => window.__bowcView3d.stats().trajectoryPoints > 10);
  const s = await stats(page);
  assert.ok(s.trees >= 2, `${s.trees} trees`);
  assert.ok(s.treeSegments > 50, `${s.treeSegments} tree segments`);
  const pictured = await shot(page), after = describe(pictured);
  assert.ok(after.blue > before.blue + 50, `no forward tree on screen (${before.blue} -> ${after.blue} bluish pixels)`);
  assert.ok(after.orange > before.orange + 50, `no backward tree on screen (${before.orange} -> ${after.orange} orange pixels)`);
  // The timeline rebuilds the trees from the events: none at the start, all at the end.
  const events = Number(await page.locator('#scrub').getAttribute('max'));
  await page.locator('#scrub').fill('1');
  await page.waitForFunction(() => window.__bowcView3d.stats().treeSegments === 0);
  await page.locator('#scrub').fill(String(Math.round(events / 2)));
  await page.waitForFunction((n) => { const m = window.__bowcView3d.stats().treeSegments; return m > 0 && m < n; }, s.treeSegments);
  await page.locator('#scrub').fill(String(events));
  await page.waitForFunction((n) => window.__bowcView3d.stats().treeSegments === n, s.treeSegments);
  // Orbit: a drag across the view turns the camera.
  const box = await canvas3d(page).boundingBox();
  const frames = (await stats(page)).frames;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + box.width / 2 + 25 * i, box.y + box.height / 2 + 6 * i);
  await page.mouse.up();
  assert.ok((await stats(page)).frames > frames, 'the drag drew nothing');
  const turned = difference(pictured, await shot(page));
  assert.ok(turned > 0.03, `the picture barely changed (${(turned * 100).toFixed(1)} % of pixels)`);
  // Idle (the 2-D view may still animate the robot): the 3-D view draws nothing new.
  const idle = (await stats(page)).frames;
  await page.waitForTimeout(600);
  assert.equal((await stats(page)).frames, idle, 'the 3-D view redraws an unchanged scene');
});

// The goal: 30 fps with 100k tree edges. Trees are batched, so a frame's cost is what the run
// added since the last one: appending 1000 edges to a 100k-edge tree must cost about what
// appending them to an empty one does, far under a 33 ms frame.
await check('trees of 100k edges grow by appending', async (page) => {
  await page.goto(`${base}/?map=quad-2`);
  await waitStatus(page, /^ready$/);
  const ms = await page.evaluate(async () => {
    const { makeView3d, setMap3d, draw3d } = await import('/src/view3d.js');
    const hook = window.__bowcView3d;
    const el = Object.assign(document.createElement('div'), { style: 'width: 800px' });
    document.body.append(el);
    const view = makeView3d(el);
    window.__bowcView3d = hook;  // the studio's view stays the one the hook reports
    await setMap3d(view, { name: 'synthetic', dimension: 3, bounds: { min: [0, 0, 0], max: [10, 10, 4] }, map: { obstacles: [] } });
    const edge = (i) => {
      const x = (i * 0.618) % 10, y = (i * 0.414) % 10, z = (i * 0.271) % 4;
      return { from: [x, y, z], points: [[x + 0.1, y, z], [x + 0.2, y + 0.1, z], [x + 0.3, y + 0.1, z + 0.1]] };
    };
    const tree = { direction: 'forward', edges: [] };
    const run = { trees: new Map([[0, tree]]), solution: null, done: null };
    const scene = { start: [1, 1, 1, 0], goal: [9, 9, 1] };
    // Reading a pixel waits for the frames asked for to be drawn (finish() may only flush).
    const gl = view.renderer.getContext();
    const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    // The page's share of a frame (appending, uploading, asking for the frame), and the
    // drawing itself, which here is software WebGL's and says nothing of a GPU's.
    let drawn = 0;
    const timed = (n) => {
      for (let k = 0; k < n; k++) tree.edges.push(edge(tree.edges.length));
      sync();
      const t0 = performance.now();
      draw3d(view, scene, run);
      const t1 = performance.now();
      sync();
      drawn = performance.now() - t1;
      return t1 - t0;
    };
    const median = (f) => [f(), f(), f()].sort((a, b) => a - b)[1];
    timed(1000);
    const small = median(() => timed(1000));
    while (tree.edges.length < 100000) timed(Math.min(10000, 100000 - tree.edges.length));
    const big = median(() => timed(1000));
    el.remove();
    return { small, big, drawn, segments: view.trees.get(0).count };
  });
  console.log(`  1000 more edges: ${ms.small.toFixed(1)} ms onto 3k, ${ms.big.toFixed(1)} ms onto 100k; ` +
              `then drawing ${ms.segments} segments in software WebGL took ${ms.drawn.toFixed(0)} ms`);
  assert.equal(ms.segments, 103000 * 3);
  // Loose, for a loaded machine: an object per edge, or redoing every edge each frame, costs far more.
  assert.ok(ms.big < 20, `appending 1000 edges to 100k took ${ms.big.toFixed(1)} ms of the page's time`);
});

await finish();
