// Editing a planar world: the built-in map's JSON (or an uploaded map) becomes the
// scenario's own inline map, sent to the server as the problem's "map". Tools add rectangles,
// circles and polygons, move, resize or delete what is under the pointer, and paint or erase
// occupancy cells. Every edit, and every placing of the start or the goal, is undoable, within
// one built-in map: choosing another map starts a new history.
import { state } from './state.js';
import { obstacleAt } from './world_query.js';
import { blankLayer, decodeRuns, encodeRuns, paintSegment } from './occupancy.js';

// Edited geometry and placed poses are kept to the millimetre: short links, round numbers.
export const r3 = (v) => Math.round(v * 1000) / 1000;

// The history holds snapshots of what editing changes: the edited map (null: the built-in
// one), the start, the goal and its radius.
const EDITED = ['customMap', 'start', 'goal', 'goalRadius'];
const history = { undo: [], redo: [] };
const takeSnapshot = () => JSON.stringify(EDITED.map((k) => state.scenario[k] ?? null));
function restore(snapshot) {
  JSON.parse(snapshot).forEach((v, i) => { state.scenario[EDITED[i]] = v; });
}
function remember(before = takeSnapshot()) {
  history.undo.push(before);
  history.redo = [];
}
export const canUndo = () => history.undo.length > 0;
export const canRedo = () => history.redo.length > 0;
export function clearHistory() {
  history.undo = [];
  history.redo = [];
}

// The map being edited; made from the built-in one on first use. A built-in map with
// occupancy cells (a ROS map) is edited through its cells, which main.js fetched into
// mapInfo.occupancyMap (GET /api/maps/{name}/occupancy).
export function editableMap() {
  if (!state.scenario.customMap) {
    const cells = state.mapInfo?.occupancyMap;
    const m = state.mapInfo?.map;
    if (cells) {
      const { dimension, bounds, obstacles, occupancy } = cells;
      state.scenario.customMap = structuredClone({ dimension, bounds, obstacles, occupancy });
    } else if (m && m.dimension === 2 && Array.isArray(m.obstacles) && typeof m.occupancy !== 'string') {
      state.scenario.customMap = { dimension: 2, bounds: m.bounds, obstacles: structuredClone(m.obstacles) };
    } else return null;
  }
  return state.scenario.customMap;
}

// An uploaded map replaces the edited one (undoably); null goes back to the built-in map.
export function replaceMap(map) {
  remember();
  state.scenario.customMap = map;
}

// The start or the goal placed by hand (undoably); a goal may bring its radius.
export function placePose(kind, pose, goalRadius = null) {
  remember();
  state.scenario[kind] = pose;
  if (goalRadius) state.scenario.goalRadius = goalRadius;
}

export function undo() {
  if (!history.undo.length) return false;
  history.redo.push(takeSnapshot());
  restore(history.undo.pop());
  return true;
}

export function redo() {
  if (!history.redo.length) return false;
  history.undo.push(takeSnapshot());
  restore(history.redo.pop());
  return true;
}

function translate(o, dx, dy) {
  const t = ([x, y]) => [r3(x + dx), r3(y + dy)];
  if (o.type === 'rect') { o.min = t(o.min); o.max = t(o.max); }
  else if (o.type === 'circle') o.center = t(o.center);
  else if (o.type === 'polygon') o.points = o.points.map(t);
}

// Resizing drags the handle nearest to where the gesture began: a rectangle's corner (the
// opposite one stays), a circle's rim, a polygon's vertex.
function resize(o, from, to) {
  if (o.type === 'rect') {
    const corner = [Math.abs(from[0] - o.min[0]) < Math.abs(from[0] - o.max[0]) ? 0 : 1,
                    Math.abs(from[1] - o.min[1]) < Math.abs(from[1] - o.max[1]) ? 0 : 1];
    const fixed = [corner[0] ? o.min[0] : o.max[0], corner[1] ? o.min[1] : o.max[1]];
    const min = [Math.min(fixed[0], to[0]), Math.min(fixed[1], to[1])].map(r3);
    const max = [Math.max(fixed[0], to[0]), Math.max(fixed[1], to[1])].map(r3);
    if (max[0] - min[0] < 0.05 || max[1] - min[1] < 0.05) return false;
    Object.assign(o, { min, max });
  } else if (o.type === 'circle') {
    const radius = r3(Math.hypot(to[0] - o.center[0], to[1] - o.center[1]));
    if (radius < 0.05) return false;
    o.radius = radius;
  } else if (o.type === 'polygon') {
    let best = 0;
    o.points.forEach((p, i) => {
      if (Math.hypot(p[0] - from[0], p[1] - from[1]) < Math.hypot(o.points[best][0] - from[0], o.points[best][1] - from[1])) best = i;
    });
    o.points[best] = to.map(r3);
  } else return false;
  return true;
}

// The obstacle a move gesture grabs is the one under the press. A resize grabs the nearest
// handle (corner, rim or vertex) within half a metre, from inside or out, else the obstacle
// under the press.
function grabbed(map, from, tool) {
  if (tool !== 'resize') return obstacleAt(map, from);
  let best = obstacleAt(map, from), bestD = 0.5;
  map.obstacles.forEach((o, k) => {
    const d = o.type === 'circle' ? Math.abs(Math.hypot(from[0] - o.center[0], from[1] - o.center[1]) - o.radius)
      : o.type === 'rect' ? Math.min(...[o.min, o.max, [o.min[0], o.max[1]], [o.max[0], o.min[1]]].map((c) => Math.hypot(c[0] - from[0], c[1] - from[1])))
      : Math.min(...o.points.map((c) => Math.hypot(c[0] - from[0], c[1] - from[1])));
    if (d < bestD) { best = k; bestD = d; }
  });
  return best;
}

// A finished drag of a tool, in world coordinates; returns whether the map changed.
// The snapshot is taken before the built-in map is copied, so the first edit undoes back to
// the built-in map itself; a gesture that changes nothing leaves no copy behind.
export function applyGesture(tool, from, to) {
  const before = takeSnapshot();
  const map = editableMap();
  if (!map) return false;
  if (!changeBy(map, tool, from, to)) {
    restore(before);
    return false;
  }
  remember(before);
  return true;
}

function changeBy(map, tool, from, to) {
  if (tool === 'rect') {
    const min = [Math.min(from[0], to[0]), Math.min(from[1], to[1])].map(r3);
    const max = [Math.max(from[0], to[0]), Math.max(from[1], to[1])].map(r3);
    if (max[0] - min[0] < 0.05 || max[1] - min[1] < 0.05) return false;
    map.obstacles.push({ type: 'rect', min, max });
    return true;
  }
  if (tool === 'circle') {
    const radius = r3(Math.hypot(to[0] - from[0], to[1] - from[1]));
    if (radius < 0.05) return false;
    map.obstacles.push({ type: 'circle', center: from.map(r3), radius });
    return true;
  }
  if (tool === 'delete') {
    const i = obstacleAt(map, to);
    if (i < 0) return false;
    map.obstacles.splice(i, 1);
    return true;
  }
  if (tool === 'move' || tool === 'resize') {
    const i = grabbed(map, from, tool);
    if (i < 0 || Math.hypot(to[0] - from[0], to[1] - from[1]) < 1e-6) return false;
    const o = structuredClone(map.obstacles[i]);
    if (tool === 'move') translate(o, to[0] - from[0], to[1] - from[1]);
    else if (!resize(o, from, to)) return false;
    map.obstacles[i] = o;
    return true;
  }
  return false;
}

// Polygons are clicked vertex by vertex; a click near the first vertex (or Enter) closes it.
let polygon = null;
export function polygonInProgress() { return polygon; }
export function cancelPolygon() { polygon = null; }
export function addPolygonPoint(p, closeDistance) {
  if (!polygon) polygon = [];
  if (polygon.length >= 3 && Math.hypot(p[0] - polygon[0][0], p[1] - polygon[0][1]) < closeDistance) return finishPolygon();
  // A double click (which closes the polygon) clicks twice on the same spot: one vertex.
  const last = polygon[polygon.length - 1];
  if (!last || Math.hypot(p[0] - last[0], p[1] - last[1]) >= closeDistance / 4) polygon.push(p.map(r3));
  return false;
}
export function finishPolygon() {
  const pts = polygon;
  polygon = null;
  if (!pts || pts.length < 3) return false;
  // A polygon with no area (collinear clicks) would be refused by the server; drop it here.
  let area = 0;
  pts.forEach((a, i) => { const b = pts[(i + 1) % pts.length]; area += a[0] * b[1] - b[0] * a[1]; });
  if (Math.abs(area) < 1e-4) return false;
  const before = takeSnapshot();
  const map = editableMap();
  if (!map) return false;
  map.obstacles.push({ type: 'polygon', points: pts });
  remember(before);
  return true;
}

// Painting: a stroke is one undo step. Cells are decoded at its start and coded back to runs
// at its end, so the map (and the URL) never holds the decoded array.
let stroke = null;
export function beginStroke() {
  const before = takeSnapshot();
  const map = editableMap();
  if (!map) return false;
  if (!map.occupancy) map.occupancy = blankLayer(map.bounds);
  stroke = { before, cells: decodeRuns(map.occupancy), changed: 0 };
  return true;
}
export function strokeTo(a, b, radius, value) {
  if (!stroke) return 0;
  const n = paintSegment(state.scenario.customMap.occupancy, stroke.cells, a, b, radius, value);
  stroke.changed += n;
  return n;
}
// The cells of the stroke in progress, for drawing it before it is coded.
export function strokeCells() { return stroke?.cells ?? null; }
export function endStroke() {
  if (!stroke) return false;
  const { before, cells, changed } = stroke;
  stroke = null;
  const map = state.scenario.customMap;
  if (!changed) {
    restore(before);
    return false;
  }
  map.occupancy = { ...map.occupancy, runs: encodeRuns(cells) };
  remember(before);
  return true;
}
