// The GP panel: a BOW window's four maps over the two control dimensions it was sampled in
// (reward mean, reward sigma, P(feasible), acquisition), each scaled to its own range, with
// the evaluated candidates on top (white: feasible, black: not; ringed: the chosen one).
import { ramp } from './colour.js';

const MAPS = ['reward_mean', 'reward_sigma', 'p_feasible', 'acquisition'];

// One map as n x n RGBA pixels. The grid is row-major over [0,1]^2 with the second
// dimension along rows; images count rows from the top, so the rows are flipped to draw
// it upwards. A flat map (no range to scale) is drawn in the ramp's middle.
export function gpPixels(values, n) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  const data = new Uint8ClampedArray(n * n * 4);
  for (let row = 0; row < n; row++)
    for (let col = 0; col < n; col++) {
      const [r, g, b] = ramp(hi > lo ? (values[row * n + col] - lo) / (hi - lo) : 0.5);
      data.set([r, g, b, 255], ((n - 1 - row) * n + col) * 4);
    }
  return data;
}

// A candidate's place on a width x height canvas, y upwards like the maps.
export function candidatePixel(c, dims, width, height) {
  return [c.z[dims[0]] * width, (1 - c.z[dims[1]]) * height];
}

export function gpCaption(window) {
  return `worker ${window.worker} (${window.direction}), ${window.candidates.length} candidates, ` +
    `chosen ${window.chosen < 0 ? 'none feasible' : `#${window.chosen}`}, t = ${window.t.toFixed(3)} s`;
}

// No window (no run, or a run of another scene): blank maps and the caption saying so.
export function clearGp(caption) {
  for (const key of MAPS) {
    const canvas = document.getElementById(`gp-${key}`);
    canvas.getContext('2d').clearRect(0, 0, canvas.width, canvas.height);
  }
  caption.textContent = 'no window yet';
}

export function drawGp(window, caption) {
  if (!window?.grid) return;
  const g = window.grid, n = g.size;
  for (const key of MAPS) {
    const canvas = document.getElementById(`gp-${key}`);
    const ctx = canvas.getContext('2d');
    const img = ctx.createImageData(n, n);
    img.data.set(gpPixels(g[key], n));
    const tmp = new OffscreenCanvas(n, n);
    tmp.getContext('2d').putImageData(img, 0, 0);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(tmp, 0, 0, canvas.width, canvas.height);
    window.candidates.forEach((c, i) => {
      const [x, y] = candidatePixel(c, g.dims, canvas.width, canvas.height);
      ctx.fillStyle = c.feasible ? '#fff' : '#000';
      ctx.beginPath();
      ctx.arc(x, y, 3, 0, 2 * Math.PI);
      ctx.fill();
      if (i === window.chosen) {
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(x, y, 6, 0, 2 * Math.PI);
        ctx.stroke();
      }
    });
  }
  caption.textContent = gpCaption(window);
}
