// The GP panel: a BOW window's four maps over the two control dimensions it was sampled in
// (reward mean, reward sigma, P(feasible), acquisition), each scaled to its own range (its
// colour bar says which), with the evaluated candidates on top (white: feasible, black: not;
// ringed: the chosen one). The axes are the model's controls, from lower to upper bound.
import { ramp, rampCss } from './colour.js';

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

// A map's range, for its colour bar.
export function valueRange(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  return [lo, hi];
}

// model: GET /api/models's entry (control names, units, bounds), or undefined.
export function axisLabels(dims, model) {
  return dims.map((d) => {
    const name = model?.control_names?.[d] ?? `control ${d}`;
    const unit = model?.control_units?.[d];
    const lo = model?.control_lower?.[d], hi = model?.control_upper?.[d];
    return { name: unit ? `${name} (${unit})` : name, lo: lo ?? 0, hi: hi ?? 1 };
  });
}

const num = (x) => (Math.abs(x) >= 100 ? x.toFixed(0) : Math.abs(x) >= 10 ? x.toFixed(1) : x.toFixed(2));

export function gpCaption(window, model) {
  const c = window.candidates[window.chosen];
  const values = (c?.control ?? []).map((u, i) => `${model?.control_names?.[i] ?? `u${i}`} ${num(u)}${model?.control_units?.[i] ? ` ${model.control_units[i]}` : ''}`);
  if (typeof c?.reward === 'number') values.push(`reward ${num(c.reward)}`);
  const chosen = !c ? 'none feasible' : `#${window.chosen}${values.length ? `: ${values.join(', ')}` : ''}`;
  return `worker ${window.worker} (${window.direction}), ${window.candidates.length} candidates, chosen ${chosen}, t = ${window.t.toFixed(3)} s`;
}

// The axes and colour bar around one map's canvas, made once.
function frame(canvas) {
  const fig = canvas.parentElement;
  if (!fig?.querySelector) return null;
  if (!fig.querySelector('.gp-x')) {
    const el = (tag, cls) => Object.assign(document.createElement(tag), { className: cls });
    const x = el('div', 'gp-x');
    x.append(el('span', 'lo'), el('span', 'name'), el('span', 'hi'));
    const bar = el('div', 'gp-bar');
    bar.append(el('span', 'lo'), el('i', ''), el('span', 'hi'));
    bar.querySelector('i').style.background = `linear-gradient(90deg,${[0, 0.25, 0.5, 0.75, 1].map(rampCss).join(',')})`;
    const y = el('div', 'gp-y');
    y.append(el('span', 'lo'), el('span', 'name'), el('span', 'hi'));
    fig.prepend(y);
    fig.append(x, bar);
  }
  return fig;
}

function labelFrame(fig, axes, range) {
  if (!fig) return;
  const [x, y] = axes;
  fig.querySelector('.gp-x .lo').textContent = num(x.lo);
  fig.querySelector('.gp-x .name').textContent = x.name;
  fig.querySelector('.gp-x .hi').textContent = num(x.hi);
  fig.querySelector('.gp-y .lo').textContent = num(y.lo);
  fig.querySelector('.gp-y .name').textContent = y.name;
  fig.querySelector('.gp-y .hi').textContent = num(y.hi);
  fig.querySelector('.gp-bar .lo').textContent = num(range[0]);
  fig.querySelector('.gp-bar .hi').textContent = num(range[1]);
}

// No window (no run, or a run of another scene): blank maps and the caption saying so.
export function clearGp(caption) {
  for (const key of MAPS) {
    const canvas = document.getElementById(`gp-${key}`);
    canvas.getContext('2d').clearRect(0, 0, canvas.width, canvas.height);
    for (const span of canvas.parentElement?.querySelectorAll?.('.gp-x span, .gp-bar span, .gp-y span') ?? []) span.textContent = '';
  }
  caption.textContent = 'no window yet';
}

export function drawGp(window, caption, model) {
  if (!window?.grid) return;
  const g = window.grid, n = g.size;
  const axes = axisLabels(g.dims, model);
  for (const key of MAPS) {
    const canvas = document.getElementById(`gp-${key}`);
    labelFrame(frame(canvas), axes, valueRange(g[key]));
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
  caption.textContent = gpCaption(window, model);
}
