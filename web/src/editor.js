// Editing a planar world: the built-in map's JSON becomes the scenario's own inline map
// (sent to the server as the problem's "map"), and the tools add rectangles and circles by
// dragging or delete what is clicked. Every edit is undoable.
import { state } from './state.js';

const history = { undo: [], redo: [] };

function snapshot() {
  history.undo.push(JSON.stringify(state.scenario.customMap));
  history.redo = [];
}

// The map being edited; made from the built-in one on first use.
export function editableMap() {
  if (!state.scenario.customMap) {
    const m = state.mapInfo?.map;
    if (!m || m.dimension !== 2 || !Array.isArray(m.obstacles)) return null;
    state.scenario.customMap = { dimension: 2, bounds: m.bounds, obstacles: structuredClone(m.obstacles) };
  }
  return state.scenario.customMap;
}

export function undo() {
  if (!history.undo.length) return false;
  history.redo.push(JSON.stringify(state.scenario.customMap));
  state.scenario.customMap = JSON.parse(history.undo.pop());
  return true;
}

export function redo() {
  if (!history.redo.length) return false;
  history.undo.push(JSON.stringify(state.scenario.customMap));
  state.scenario.customMap = JSON.parse(history.redo.pop());
  return true;
}

function inside(o, [x, y]) {
  if (o.type === 'rect') return x >= o.min[0] && x <= o.max[0] && y >= o.min[1] && y <= o.max[1];
  if (o.type === 'circle') return Math.hypot(x - o.center[0], y - o.center[1]) <= o.radius;
  if (o.type === 'polygon') {
    let c = false;
    const p = o.points;
    for (let i = 0, j = p.length - 1; i < p.length; j = i++)
      if ((p[i][1] > y) !== (p[j][1] > y) && x < ((p[j][0] - p[i][0]) * (y - p[i][1])) / (p[j][1] - p[i][1]) + p[i][0]) c = !c;
    return c;
  }
  return false;
}

// A finished gesture of a tool, in world coordinates; returns whether the map changed.
export function applyGesture(tool, from, to) {
  const map = editableMap();
  if (!map) return false;
  const r = (v) => Math.round(v * 1000) / 1000;
  if (tool === 'rect') {
    const min = [Math.min(from[0], to[0]), Math.min(from[1], to[1])].map(r);
    const max = [Math.max(from[0], to[0]), Math.max(from[1], to[1])].map(r);
    if (max[0] - min[0] < 0.05 || max[1] - min[1] < 0.05) return false;
    snapshot();
    map.obstacles.push({ type: 'rect', min, max });
    return true;
  }
  if (tool === 'circle') {
    const radius = r(Math.hypot(to[0] - from[0], to[1] - from[1]));
    if (radius < 0.05) return false;
    snapshot();
    map.obstacles.push({ type: 'circle', center: from.map(r), radius });
    return true;
  }
  if (tool === 'delete') {
    for (let i = map.obstacles.length - 1; i >= 0; i--)
      if (inside(map.obstacles[i], to)) {
        snapshot();
        map.obstacles.splice(i, 1);
        return true;
      }
  }
  return false;
}
