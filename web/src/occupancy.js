// Occupancy cells of an edited map, as the server takes them inline (inline_occupancy.hpp):
// {resolution, origin: [x, y], width, height, runs}, ROS semantics (row 0 is the top, origin
// the lower-left corner), `runs` alternating free and occupied counts, free first. Painting
// works on the decoded cells; the map keeps only the runs, so the URL and the saved scenario
// stay small.

// The cells a layer's runs describe: Uint8Array, row-major from the top row, 1 = occupied.
export function decodeRuns(layer) {
  const cells = new Uint8Array(layer.width * layer.height);
  let at = 0;
  layer.runs.forEach((n, k) => {
    if (k % 2 === 1) cells.fill(1, at, at + n);
    at += n;
  });
  if (at !== cells.length) throw new Error(`occupancy runs cover ${at} of ${cells.length} cells`);
  return cells;
}

export function encodeRuns(cells) {
  const runs = [];
  let current = 0, n = 0;
  for (const c of cells) {
    const v = c ? 1 : 0;
    if (v === current) { n++; continue; }
    runs.push(n);
    current = v;
    n = 1;
  }
  runs.push(n);
  return runs;
}

// A free layer over a map's bounds, fine enough to paint doors in and small enough
// (at most `maxSide` cells a side) for the server's grid cap.
export function blankLayer(bounds, maxSide = 400) {
  const w = bounds.max[0] - bounds.min[0], h = bounds.max[1] - bounds.min[1];
  const raw = Math.max(w, h) / maxSide;
  // A round resolution (1, 2 or 5 times a power of ten) so painted walls land on round numbers.
  const p = 10 ** Math.floor(Math.log10(raw));
  const resolution = [1, 2, 5, 10].map((m) => m * p).find((r) => r >= raw);
  const width = Math.ceil(w / resolution), height = Math.ceil(h / resolution);
  return { resolution, origin: [bounds.min[0], bounds.min[1]], width, height, runs: [width * height] };
}

// The cell under a world point, or null off the layer.
export function cellAt(layer, [x, y]) {
  const col = Math.floor((x - layer.origin[0]) / layer.resolution);
  const row = layer.height - 1 - Math.floor((y - layer.origin[1]) / layer.resolution);
  if (col < 0 || row < 0 || col >= layer.width || row >= layer.height) return null;
  return { col, row };
}

// Sets (value 1) or clears (0) every cell whose centre lies within `radius` of the segment
// a-b: one brush stroke between two mouse positions, so a fast drag leaves no gaps.
export function paintSegment(layer, cells, a, b, radius, value) {
  const res = layer.resolution;
  const lo = [Math.min(a[0], b[0]) - radius, Math.min(a[1], b[1]) - radius];
  const hi = [Math.max(a[0], b[0]) + radius, Math.max(a[1], b[1]) + radius];
  const c0 = Math.max(0, Math.floor((lo[0] - layer.origin[0]) / res));
  const c1 = Math.min(layer.width - 1, Math.floor((hi[0] - layer.origin[0]) / res));
  const j0 = Math.max(0, Math.floor((lo[1] - layer.origin[1]) / res));
  const j1 = Math.min(layer.height - 1, Math.floor((hi[1] - layer.origin[1]) / res));
  const dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  let changed = 0;
  for (let j = j0; j <= j1; j++)
    for (let c = c0; c <= c1; c++) {
      const x = layer.origin[0] + (c + 0.5) * res, y = layer.origin[1] + (j + 0.5) * res;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / len2)) : 0;
      if (Math.hypot(x - a[0] - t * dx, y - a[1] - t * dy) > radius) continue;
      const k = (layer.height - 1 - j) * layer.width + c;
      if (cells[k] !== value) { cells[k] = value; changed++; }
    }
  return changed;
}

// Whether any occupied cell's square comes within `radius` of a point (the robot's disc).
export function occupiedNear(layer, cells, [x, y], radius) {
  const res = layer.resolution;
  const c0 = Math.floor((x - radius - layer.origin[0]) / res), c1 = Math.floor((x + radius - layer.origin[0]) / res);
  const j0 = Math.floor((y - radius - layer.origin[1]) / res), j1 = Math.floor((y + radius - layer.origin[1]) / res);
  for (let j = j0; j <= j1; j++)
    for (let c = c0; c <= c1; c++) {
      // Off the image counts as occupied, as on the server.
      const off = c < 0 || j < 0 || c >= layer.width || j >= layer.height;
      if (!off && !cells[(layer.height - 1 - j) * layer.width + c]) continue;
      const qx = Math.max(layer.origin[0] + c * res, Math.min(x, layer.origin[0] + (c + 1) * res));
      const qy = Math.max(layer.origin[1] + j * res, Math.min(y, layer.origin[1] + (j + 1) * res));
      if (Math.hypot(x - qx, y - qy) < radius) return true;
    }
  return false;
}
