// What the studio can tell about a planar map before asking the server: which obstacle is
// under a point, and whether the robot's disc fits there (start and goal placement is
// refused on the spot, rather than by a 422 after pressing Plan).
import { decodeRuns, occupiedNear } from './occupancy.js';

export function inside(o, [x, y]) {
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

function segmentDistance([x, y], a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / len2)) : 0;
  return Math.hypot(x - a[0] - t * dx, y - a[1] - t * dy);
}

// Distance from a point to an obstacle's boundary, negative inside.
export function signedDistance(o, p) {
  const [x, y] = p;
  if (o.type === 'circle') return Math.hypot(x - o.center[0], y - o.center[1]) - o.radius;
  if (o.type === 'rect') {
    const dx = Math.max(o.min[0] - x, x - o.max[0]), dy = Math.max(o.min[1] - y, y - o.max[1]);
    return dx > 0 || dy > 0 ? Math.hypot(Math.max(dx, 0), Math.max(dy, 0)) : Math.max(dx, dy);
  }
  if (o.type === 'polygon') {
    let d = Infinity;
    o.points.forEach((a, i) => { d = Math.min(d, segmentDistance(p, a, o.points[(i + 1) % o.points.length])); });
    return inside(o, p) ? -d : d;
  }
  return Infinity;
}

// The topmost obstacle under a point (the last drawn), or -1.
export function obstacleAt(map, p) {
  for (let i = map.obstacles.length - 1; i >= 0; i--) if (inside(map.obstacles[i], p)) return i;
  return -1;
}

const decoded = new WeakMap();  // occupancy layer -> its cells, decoded once
function cellsOf(layer) {
  if (!decoded.has(layer)) decoded.set(layer, decodeRuns(layer));
  return decoded.get(layer);
}

// Why a disc of `radius` at p does not fit in the map, or null when it does.
export function blockedReason(map, p, radius) {
  const b = map.bounds;
  if (p[0] - radius < b.min[0] || p[0] + radius > b.max[0] || p[1] - radius < b.min[1] || p[1] + radius > b.max[1])
    return 'too close to the edge of the map';
  for (const o of map.obstacles ?? []) if (signedDistance(o, p) < radius) return `in or too close to a ${o.type}`;
  if (map.occupancy && typeof map.occupancy === 'object' && occupiedNear(map.occupancy, cellsOf(map.occupancy), p, radius))
    return 'in or too close to occupied cells';
  return null;
}
