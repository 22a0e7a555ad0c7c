// The legend under the map: what each colour and mark in the picture means, only for what
// is drawn now, and a scale bar. Items are plain data (legendItems), drawn as HTML so that
// they stay sharp on a projector.
import { treeColour } from './render.js';
import { rampCss } from './colour.js';

// A round length whose bar is 60 to 150 pixels long, at pxPerMetre on screen.
export function scaleBarMetres(pxPerMetre) {
  for (const m of [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500]) if (m * pxPerMetre >= 60) return m;
  return 1000;
}

const speedOf = (traj) => (s) => (traj.model === 'quadrotor' ? Math.hypot(s[4], s[5], s[6]) : Math.abs(s[3]));

// scene: { builtInPicture, planar, start, goal, goalRadius, robotRadius, footprint }; run as
// in state.js (or null); pxPerMetre of the map on screen.
export function legendItems(scene, run, pxPerMetre) {
  const items = [];
  if (scene.builtInPicture && scene.planar) {
    items.push({ kind: 'swatch', colour: '#282830', label: 'obstacle' });
    items.push({ kind: 'swatch', colour: '#e4e4e4', label: 'grey bands: each metre of clearance' });
  } else if (scene.planar) items.push({ kind: 'swatch', colour: '#2b2b33', label: 'obstacle or occupied cell' });
  if (scene.start) items.push({ kind: 'dot', colour: '#2ca02c', label: 'start (line: heading)' });
  if (scene.goal) items.push({ kind: 'ring', colour: '#d62728', label: `goal (radius ${(scene.goalRadius ?? 0.3).toFixed(2)} m)` });
  if (run) {
    const workers = [...run.trees.entries()].sort(([a], [b]) => a - b);
    for (const direction of ['forward', 'backward']) {
      const mine = workers.filter(([, t]) => t.direction === direction);
      if (!mine.length) continue;
      items.push({ kind: 'trees', colours: mine.map(([w]) => treeColour(direction, w)),
                   label: `${direction} tree${mine.length > 1 ? `s, workers ${mine.map(([w]) => w).join(', ')}` : `, worker ${mine[0][0]}`}` });
    }
    if (run.lastWindow && !run.done) items.push({ kind: 'swatch', colour: 'rgba(90,90,90,0.8)', label: "window's candidates (red: would collide)" });
    if (run.connections?.length && !run.done) {
      items.push({ kind: 'dash', colour: 'rgba(90,90,90,0.8)', label: 'connection tried' });
      if (run.connections.some((c) => c.accepted)) items.push({ kind: 'swatch', colour: '#d4008f', label: 'bridge' });
    }
    const traj = run.done?.trajectory;
    if (traj?.states?.length > 1) {
      const vmax = Math.max(...traj.states.map(speedOf(traj)));
      items.push({ kind: 'ramp', label: `trajectory speed, 0 to ${vmax.toFixed(2)} m/s` });
      if (scene.footprint) items.push({ kind: 'dot', colour: 'rgba(148,103,189,0.7)', label: `robot (radius ${(scene.robotRadius ?? 0.3).toFixed(2)} m)` });
    } else if (run.solution) items.push({ kind: 'swatch', colour: '#111', label: 'solution found' });
  }
  if (pxPerMetre > 0) {
    const m = scaleBarMetres(pxPerMetre);
    items.push({ kind: 'scale', px: Math.round(m * pxPerMetre), label: `${m} m` });
  }
  return items;
}

function itemElement(it) {
  const span = (cls, style = '') => Object.assign(document.createElement('span'), { className: cls, style });
  const el = span('item');
  el.dataset.kind = it.kind;
  if (it.kind === 'swatch') el.append(span('swatch', `background:${it.colour}`));
  else if (it.kind === 'dot') el.append(span('dot', `background:${it.colour}`));
  else if (it.kind === 'ring') el.append(span('dot', `border:2px solid ${it.colour};background:rgba(214,39,40,0.25)`));
  else if (it.kind === 'dash') el.append(span('swatch', `background:repeating-linear-gradient(90deg,${it.colour} 0 4px,transparent 4px 7px);height:2px`));
  else if (it.kind === 'trees') for (const c of it.colours) el.append(span('swatch', `background:${c}`));
  else if (it.kind === 'ramp') el.append(span('ramp', `background:linear-gradient(90deg,${[0, 0.25, 0.5, 0.75, 1].map(rampCss).join(',')})`));
  else if (it.kind === 'scale') el.append(span('scalebar', `width:${it.px}px`));
  el.append(document.createTextNode(it.label));
  return el;
}

// Redraws only when what it says changes (it is asked every frame).
export function renderLegend(el, items) {
  const key = JSON.stringify(items);
  if (el.dataset.key === key) return;
  el.dataset.key = key;
  el.replaceChildren(...items.map(itemElement));
}
