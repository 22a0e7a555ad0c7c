// How fast the studio draws trees, in chromium against a real server: the studio's own
// render.js (trees on an incrementally drawn layer) beside the per-edge redraw it replaced,
// run in the same page, at 10k to 300k edges; plus how long the page takes to be ready.
//
//   node bench/studio_render.mjs build/server/bowconnect-server .     (prints Markdown)
//
// A frame here is what the studio does on each animation frame: the map, the trees, the
// trajectory and markers. "live" frames add 300 new edges each (a fast run streaming), "idle"
// frames add none (the footprint animating over a finished run). Times are medians of 40.
import { startServer, launchBrowser, waitStatus } from '../tests/web/support/harness.mjs';

const [serverBin, src] = process.argv.slice(2);
const { server, base } = await startServer(serverBin, src);
const browser = await launchBrowser();
const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });

const ready = [];
for (let i = 0; i < 5; i++) {
  const t0 = Date.now();
  await page.goto(`${base}/?map=forest`);
  await waitStatus(page, /^ready$/);
  ready.push(Date.now() - t0);
}

const rows = await page.evaluate(async () => {
  const { makeView, setMap, draw, toPixel } = await import('/src/render.js');
  const canvas = document.createElement('canvas');
  document.body.append(canvas);
  const bounds = { min: [0, 0], max: [30, 30] };
  const scene = { customMap: { dimension: 2, bounds, obstacles: [] }, start: [1, 1, 0], goal: [29, 29], robotRadius: 0.3 };
  // Random short edges (5 states each, as the server sends them) over 4 workers.
  let seed = 1;
  const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const edge = () => {
    const x = rnd() * 30, y = rnd() * 30, pts = [];
    for (let k = 1; k <= 5; k++) pts.push([x + 0.05 * k, y + 0.03 * k]);
    return { from: [x, y], points: pts };
  };
  const runOf = (n) => {
    const trees = new Map();
    for (let w = 0; w < 4; w++) trees.set(w, { direction: w % 2 ? 'backward' : 'forward', edges: [] });
    for (let i = 0; i < n; i++) trees.get(i % 4).edges.push(edge());
    return { id: `r${n}`, trees, events: [], windows: 0, lastWindow: null, solution: null, done: null };
  };
  // The drawing it replaced: every edge stroked on its own, every frame.
  const perEdge = (view, run) => {
    const { ctx } = view;
    ctx.clearRect(0, 0, view.canvas.width, view.canvas.height);
    ctx.lineWidth = 1;
    for (const tree of run.trees.values()) {
      ctx.strokeStyle = tree.direction === 'forward' ? 'rgba(31,119,180,0.55)' : 'rgba(255,127,14,0.55)';
      for (const e of tree.edges) {
        ctx.beginPath();
        ctx.moveTo(...toPixel(view, e.from));
        for (const p of e.points) ctx.lineTo(...toPixel(view, p));
        ctx.stroke();
      }
    }
  };
  // A frame is timed to the end of the GPU-less raster: getImageData of one pixel forces it.
  const time = (f) => {
    const t0 = performance.now();
    f();
    canvas.getContext('2d').getImageData(0, 0, 1, 1);
    return performance.now() - t0;
  };
  const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const out = [];
  for (const n of [10000, 30000, 100000, 300000]) {
    const view = makeView(canvas);
    setMap(view, null, bounds);
    const run = runOf(n);
    const first = time(() => draw(view, scene, run));
    const idle = [], live = [], old = [];
    for (let i = 0; i < 40; i++) idle.push(time(() => draw(view, scene, run)));
    for (let i = 0; i < 40; i++) {
      for (let k = 0; k < 300; k++) run.trees.get(k % 4).edges.push(edge());
      live.push(time(() => draw(view, scene, run)));
    }
    const reps = n >= 100000 ? 5 : 11;
    for (let i = 0; i < reps; i++) old.push(time(() => perEdge(view, run)));
    out.push({ n, first: first, idle: median(idle), live: median(live), old: median(old) });
  }
  return out;
});

const f = (ms) => ms.toFixed(1);
console.log(`Studio rendering (chromium ${browser.version()}, headless, software raster; 800 x 800 canvas)\n`);
console.log('| tree edges | first draw ms | idle frame ms (fps) | live frame ms, +300 edges (fps) | per-edge redraw ms (fps) | live speed-up |');
console.log('|---:|---:|---:|---:|---:|---:|');
for (const r of rows)
  console.log(`| ${r.n} | ${f(r.first)} | ${f(r.idle)} (${Math.round(1000 / r.idle)}) | ${f(r.live)} (${Math.round(1000 / r.live)}) | ${f(r.old)} (${(1000 / r.old).toFixed(1)}) | ${(r.old / r.live).toFixed(0)}x |`);
const med = [...ready].sort((a, b) => a - b)[2];
console.log(`\nPage ready (navigation to status "ready", default map, localhost): median ${med} ms of 5 (${ready.join(', ')} ms)`);
await browser.close();
server.kill('SIGTERM');
