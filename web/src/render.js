// Drawing: the map picture (from the server, north up over the map's bounds), the trees
// (forward blue, backward orange, a shade per worker), the solution, start and goal.
import { rampCss } from './colour.js';
import { decodeRuns } from './occupancy.js';
import { plannerColour } from './compare.js';

// Forward trees in blues, backward in oranges; workers of one direction differ in lightness
// so a teacher can point at "worker 3's tree".
const HUES = { forward: 205, backward: 28 };
export function treeColour(direction, worker) {
  const light = [38, 52, 30, 60, 45][worker % 5];
  return `hsla(${HUES[direction] ?? 280}, 75%, ${light}%, 0.6)`;
}

export function makeView(canvas) {
  return { canvas, ctx: canvas.getContext('2d'), image: null, bounds: null };
}

export function setMap(view, image, bounds) {
  view.image = image;
  view.bounds = bounds;
  const w = bounds.max[0] - bounds.min[0], h = bounds.max[1] - bounds.min[1];
  const scale = 800 / Math.max(w, h);
  view.canvas.width = Math.round(w * scale);
  view.canvas.height = Math.round(h * scale);
}

export function toPixel(view, p) {
  const b = view.bounds, c = view.canvas;
  return [((p[0] - b.min[0]) / (b.max[0] - b.min[0])) * c.width, ((b.max[1] - p[1]) / (b.max[1] - b.min[1])) * c.height];
}

export function toWorld(view, x, y) {
  const b = view.bounds, c = view.canvas;
  return [b.min[0] + (x / c.width) * (b.max[0] - b.min[0]), b.max[1] - (y / c.height) * (b.max[1] - b.min[1])];
}

function polyline(ctx, view, pts, from) {
  ctx.beginPath();
  const [x0, y0] = toPixel(view, from ?? pts[0]);
  ctx.moveTo(x0, y0);
  for (const p of pts) ctx.lineTo(...toPixel(view, p));
  ctx.stroke();
}

// The trees live on their own canvas, drawn incrementally: a frame draws only the edges that
// arrived since the last one, in one path per tree, so 100k edges cost no more per frame than
// a few hundred (bench/studio_render.mjs). Any shrink (another run, the timeline moved back, a
// resize) starts the layer over.
function treeLayer(view, run) {
  const { canvas } = view;
  let L = view.trees;
  if (!L || L.canvas.width !== canvas.width || L.canvas.height !== canvas.height || L.runId !== run.id ||
      [...L.drawn].some(([w, n]) => (run.trees.get(w)?.edges.length ?? 0) < n)) {
    const c = L?.canvas ?? document.createElement('canvas');
    c.width = canvas.width;
    c.height = canvas.height;
    L = view.trees = { canvas: c, ctx: c.getContext('2d'), runId: run.id, drawn: new Map() };
  }
  const ctx = L.ctx;
  ctx.lineWidth = 1;
  for (const [worker, tree] of run.trees) {
    const from = L.drawn.get(worker) ?? 0;
    if (from >= tree.edges.length) continue;
    ctx.strokeStyle = treeColour(tree.direction, worker);
    ctx.beginPath();
    // Each edge is a chain of states hanging from the node at `from`.
    for (let k = from; k < tree.edges.length; k++) {
      const e = tree.edges[k];
      ctx.moveTo(...toPixel(view, e.from ?? e.points[0]));
      for (const p of e.points) ctx.lineTo(...toPixel(view, p));
    }
    ctx.stroke();
    L.drawn.set(worker, tree.edges.length);
  }
  return L.canvas;
}

// Connection attempts between the trees: a dashed grey line for a pair that failed the
// kinematic test or whose bridge did not close, the bridge itself in magenta when it did, the
// latest attempt ringed.
function drawConnections(ctx, view, connections) {
  connections.forEach((c, i) => {
    const latest = i === connections.length - 1;
    if (c.accepted && c.bridge?.length > 1) {
      ctx.strokeStyle = '#d4008f';
      ctx.lineWidth = 3;
      polyline(ctx, view, c.bridge);
    } else {
      ctx.strokeStyle = latest ? 'rgba(120,0,90,0.9)' : 'rgba(90,90,90,0.45)';
      ctx.lineWidth = 1;
      ctx.setLineDash([4, 3]);
      polyline(ctx, view, [c.forward, c.backward]);
      ctx.setLineDash([]);
    }
    if (latest) {
      ctx.strokeStyle = '#d4008f';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(...toPixel(view, c.backward), 6, 0, 2 * Math.PI);
      ctx.stroke();
    }
  });
}

// The robot's footprint at one state of the trajectory: its disc and heading.
function drawFootprint(ctx, view, traj, k, radius) {
  const s = traj.states[Math.min(k, traj.states.length - 1)];
  const scale = view.canvas.width / (view.bounds.max[0] - view.bounds.min[0]);
  const [x, y] = toPixel(view, s);
  const heading = traj.model === 'quadrotor' ? s[3] : s[2];
  const r = Math.max(3, radius * scale);
  ctx.fillStyle = 'rgba(148,103,189,0.45)';
  ctx.strokeStyle = '#4b2a6b';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + r * Math.cos(heading), y - r * Math.sin(heading));
  ctx.stroke();
}

// A polygon being clicked, and the outline of a drag in progress.
function drawPending(ctx, view, pending) {
  ctx.strokeStyle = '#9467bd';
  ctx.setLineDash([6, 4]);
  ctx.lineWidth = 2;
  if (pending.polygon?.length) {
    polyline(ctx, view, pending.polygon);
    for (const p of pending.polygon) {
      ctx.beginPath();
      ctx.arc(...toPixel(view, p), 3, 0, 2 * Math.PI);
      ctx.stroke();
    }
  }
  const { tool, from, to } = pending.drag ?? {};
  if (from && to && tool === 'rect') polyline(ctx, view, [from, [to[0], from[1]], to, [from[0], to[1]], from]);
  else if (from && to && tool === 'circle') {
    const scale = view.canvas.width / (view.bounds.max[0] - view.bounds.min[0]);
    ctx.beginPath();
    ctx.arc(...toPixel(view, from), Math.hypot(to[0] - from[0], to[1] - from[1]) * scale, 0, 2 * Math.PI);
    ctx.stroke();
  } else if (from && to && (tool === 'move' || tool === 'resize')) polyline(ctx, view, [from, to]);
  ctx.setLineDash([]);
}

// The last BOW window in the map: every candidate's rollout (grey if it stays clear, red if
// not, the chosen one thick), its end coloured by the acquisition at that candidate's control:
// the learned local cost map.
function drawWindow(ctx, view, w) {
  const g = w.grid;
  let lo = Infinity, hi = -Infinity;
  for (const v of g?.acquisition ?? []) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  w.candidates.forEach((c, i) => {
    if (c.rollout.length < 2) return;
    ctx.strokeStyle = c.feasible ? 'rgba(90,90,90,0.8)' : 'rgba(200,30,30,0.8)';
    ctx.lineWidth = i === w.chosen ? 3 : 1;
    polyline(ctx, view, c.rollout);
    if (!g) return;
    const n = g.size, col = Math.min(n - 1, Math.floor(c.z[g.dims[0]] * n)), row = Math.min(n - 1, Math.floor(c.z[g.dims[1]] * n));
    const a = g.acquisition[row * n + col];
    ctx.fillStyle = rampCss(hi > lo ? (a - lo) / (hi - lo) : 0.5);
    ctx.beginPath();
    ctx.arc(...toPixel(view, c.rollout[c.rollout.length - 1]), 4, 0, 2 * Math.PI);
    ctx.fill();
  });
}

// The returned trajectory, coloured by speed over a dark outline.
function drawTrajectory(ctx, view, traj) {
  const speed = (s) => (traj.model === 'quadrotor' ? Math.hypot(s[4], s[5], s[6]) : Math.abs(s[3]));
  const vmax = Math.max(1e-9, ...traj.states.map(speed));
  const pts = traj.states.map((s) => [s[0], s[1]]);
  ctx.strokeStyle = '#111';
  ctx.lineWidth = 5;
  polyline(ctx, view, pts);
  ctx.lineWidth = 3;
  for (let k = 0; k + 1 < pts.length; k++) {
    ctx.strokeStyle = rampCss(speed(traj.states[k]) / vmax);
    ctx.beginPath();
    ctx.moveTo(...toPixel(view, pts[k]));
    ctx.lineTo(...toPixel(view, pts[k + 1]));
    ctx.stroke();
  }
}

// Occupancy cells as a picture one pixel per cell, cached per layer (its runs change identity
// on every edit), or drawn from the cells of a stroke in progress.
const cellPictures = new WeakMap();
function cellPicture(layer, liveCells) {
  if (!liveCells && cellPictures.has(layer)) return cellPictures.get(layer);
  const cells = liveCells ?? decodeRuns(layer);
  const c = document.createElement('canvas');
  c.width = layer.width;
  c.height = layer.height;
  const cx = c.getContext('2d');
  const img = cx.createImageData(layer.width, layer.height);
  for (let i = 0; i < cells.length; i++) {
    const v = cells[i] ? 43 : 255;
    img.data.set([v, v, cells[i] ? 51 : 255, 255], 4 * i);
  }
  cx.putImageData(img, 0, 0);
  if (!liveCells) cellPictures.set(layer, c);
  return c;
}

// An inline planar map (the editor's): occupancy cells and obstacles over white.
function drawVectorMap(ctx, view, map, liveCells) {
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, view.canvas.width, view.canvas.height);
  const occ = map.occupancy;
  if (occ && typeof occ === 'object') {
    const [x0, y0] = toPixel(view, [occ.origin[0], occ.origin[1] + occ.height * occ.resolution]);
    const [x1, y1] = toPixel(view, [occ.origin[0] + occ.width * occ.resolution, occ.origin[1]]);
    ctx.imageSmoothingEnabled = false;  // cells stay crisp squares when zoomed
    ctx.drawImage(cellPicture(occ, liveCells), x0, y0, x1 - x0, y1 - y0);
    ctx.imageSmoothingEnabled = true;
  }
  ctx.fillStyle = '#2b2b33';
  const s = view.canvas.width / (view.bounds.max[0] - view.bounds.min[0]);
  for (const o of map.obstacles) {
    ctx.beginPath();
    if (o.type === 'rect') {
      const [x0, y0] = toPixel(view, [o.min[0], o.max[1]]), [x1, y1] = toPixel(view, [o.max[0], o.min[1]]);
      ctx.rect(x0, y0, x1 - x0, y1 - y0);
    } else if (o.type === 'circle') {
      ctx.arc(...toPixel(view, o.center), o.radius * s, 0, 2 * Math.PI);
    } else if (o.type === 'polygon') {
      o.points.forEach((p, i) => (i ? ctx.lineTo(...toPixel(view, p)) : ctx.moveTo(...toPixel(view, p))));
      ctx.closePath();
    }
    ctx.fill();
  }
}

// Trajectories of a comparison, each in its planner's colour.
function drawComparison(ctx, view, results) {
  results.forEach((r) => {
    const s = r.traj?.solved ? r.traj.states : null;
    if (!s) return;
    ctx.strokeStyle = plannerColour(r.planner);
    ctx.lineWidth = 2.5;
    polyline(ctx, view, s.map((x) => [x[0], x[1]]));
  });
}

export function draw(view, scenario, run, comparison = null) {
  const { ctx, canvas } = view;
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (scenario.customMap && view.bounds) drawVectorMap(ctx, view, scenario.customMap, scenario.liveCells);
  else if (view.image) ctx.drawImage(view.image, 0, 0, canvas.width, canvas.height);
  if (!view.bounds) return;
  // A run (or comparison) of the scene before the last edit is drawn faded under the edit.
  ctx.globalAlpha = scenario.stale ? 0.3 : 1;
  if (run) {
    ctx.drawImage(treeLayer(view, run), 0, 0);
    if (run.lastWindow && !run.done) drawWindow(ctx, view, run.lastWindow);
    if (run.connections?.length && !run.done) drawConnections(ctx, view, run.connections);
    const traj = run.done?.trajectory;
    if (traj?.states?.length > 1) {
      drawTrajectory(ctx, view, traj);
      if (scenario.footprintAt != null) drawFootprint(ctx, view, traj, scenario.footprintAt, scenario.robotRadius ?? 0.3);
    }
    else if (run.solution) {
      ctx.strokeStyle = '#111';
      ctx.lineWidth = 3;
      polyline(ctx, view, run.solution);
    }
  }
  if (comparison) drawComparison(ctx, view, comparison.results);
  ctx.globalAlpha = 1;
  if (scenario.pending) drawPending(ctx, view, scenario.pending);
  const scale = canvas.width / (view.bounds.max[0] - view.bounds.min[0]);
  const r = Math.max(4, (scenario.robotRadius ?? 0.3) * scale);
  if (scenario.goal) {
    const [x, y] = toPixel(view, scenario.goal);
    ctx.fillStyle = 'rgba(214,39,40,0.25)';
    ctx.strokeStyle = '#d62728';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(x, y, Math.max(3, (scenario.goalRadiusShown ?? 0.3) * scale), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  if (scenario.start) {
    const [x, y] = toPixel(view, scenario.start);
    const heading = scenario.start.length === 4 ? scenario.start[3] : scenario.start[2] ?? 0;
    ctx.fillStyle = '#2ca02c';
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = '#145214';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + 2.5 * r * Math.cos(heading), y - 2.5 * r * Math.sin(heading));
    ctx.stroke();
  }
}
