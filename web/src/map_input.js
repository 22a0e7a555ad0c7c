// The pointer on the map: placing start and goal, and the editing tools. Placement is
// refused on the spot (with the reason in the status line) when the robot would not fit.
import { state } from './state.js';
import { toWorld } from './render.js';
import { applyGesture, addPolygonPoint, finishPolygon, cancelPolygon, polygonInProgress,
         beginStroke, strokeTo, endStroke, strokeCells, editableMap, placePose, r3 } from './editor.js';
import { blockedReason } from './world_query.js';

// Extra drawing the map needs while the pointer works: the gesture's outline, the polygon
// being clicked, the cells of a stroke in progress.
export function pendingScene() {
  return { pending: { polygon: polygonInProgress(), drag: dragPreview }, liveCells: strokeCells() };
}

let dragPreview = null;

// ui: { canvas, view, tool (select), brush (number input, metres), onEdited(), say(text) }
export function attachMapInput(ui) {
  const { canvas, view } = ui;
  const worldAt = (ev) => {
    const r = canvas.getBoundingClientRect();
    return toWorld(view, (ev.clientX - r.left) * (canvas.width / r.width), (ev.clientY - r.top) * (canvas.height / r.height));
  };
  const metresPerPixel = () => {
    const r = canvas.getBoundingClientRect();
    return (view.bounds.max[0] - view.bounds.min[0]) / r.width;
  };
  const map = () => state.scenario.customMap ?? state.mapInfo?.occupancyMap ?? state.mapInfo?.map;
  const robotRadius = () => state.mapInfo?.problem?.robot_radius ?? 0.3;
  const refused = (what, p, radius) => {
    const m = map();
    const why = m && m.dimension === 2 && m.bounds ? blockedReason(m, p, radius) : null;
    if (why) ui.say(`${what} refused at (${p[0].toFixed(2)}, ${p[1].toFixed(2)}): ${why}`);
    return why !== null;
  };

  let press = null, last = null;
  canvas.addEventListener('mousedown', (ev) => {
    if (!view.bounds) return;
    press = worldAt(ev);
    last = press;
    const tool = ui.tool.value;
    if (tool === 'paint' || tool === 'erase') {
      if (!beginStroke()) { press = null; return ui.say('this map cannot be edited here (3-D maps are edited in their files)'); }
      strokeTo(press, press, Number(ui.brush.value) || 0.3, tool === 'paint' ? 1 : 0);
      ui.onEdited(false);
    }
  });
  canvas.addEventListener('mousemove', (ev) => {
    if (!press) return;
    const p = worldAt(ev), tool = ui.tool.value;
    if (tool === 'paint' || tool === 'erase') {
      if (strokeTo(last, p, Number(ui.brush.value) || 0.3, tool === 'paint' ? 1 : 0)) ui.onEdited(false);
    } else if (tool !== 'place' && tool !== 'polygon') {
      dragPreview = { tool, from: press, to: p };
      ui.onEdited(false);
    }
    last = p;
  });
  window.addEventListener('mouseup', (ev) => {
    if (!press) return;
    const from = press, to = ev.target === canvas ? worldAt(ev) : last;
    press = null;
    dragPreview = null;
    const tool = ui.tool.value;
    if (tool === 'paint' || tool === 'erase') return ui.onEdited(endStroke());
    if (tool === 'polygon') {
      if (!editableMap()) return ui.say('this map cannot be edited here (3-D maps are edited in their files)');
      // A click near the first vertex closes the polygon: 8 pixels, whatever the zoom.
      return ui.onEdited(addPolygonPoint(to, 8 * metresPerPixel()));
    }
    if (tool !== 'place') return ui.onEdited(applyGesture(tool, from, to));
    const dx = to[0] - from[0], dy = to[1] - from[1], dragged = Math.hypot(dx, dy) > 0.2;
    from[0] = r3(from[0]);
    from[1] = r3(from[1]);
    if (ev.shiftKey) {
      const radius = dragged ? Math.round(Math.hypot(dx, dy) * 1000) / 1000 : null;
      if (refused('goal', from, robotRadius())) return ui.onEdited(false);
      const old = state.scenario.goal ?? [];
      placePose('goal', [from[0], from[1], ...old.slice(2)], radius);
    } else {
      if (refused('start', from, robotRadius())) return ui.onEdited(false);
      // x and y from the press; the heading from the drag, else as it was (3-D: height kept).
      const old = state.scenario.start ?? [from[0], from[1], 0];
      const start = [from[0], from[1], ...old.slice(2)];
      if (start.length < 3) start.push(0);
      if (dragged) start[start.length === 4 ? 3 : 2] = r3(Math.atan2(dy, dx));
      placePose('start', start);
    }
    ui.say(`${ev.shiftKey ? 'goal' : 'start'} placed`);
    ui.onEdited(true);
  });
  canvas.addEventListener('dblclick', () => ui.onEdited(finishPolygon()));
  document.addEventListener('keydown', (ev) => {
    if (ui.tool.value !== 'polygon' || ['INPUT', 'SELECT', 'TEXTAREA'].includes(ev.target.tagName)) return;
    if (ev.key === 'Enter') ui.onEdited(finishPolygon());
    if (ev.key === 'Escape') { cancelPolygon(); ui.onEdited(false); }
  });
  ui.tool.addEventListener('change', () => { cancelPolygon(); ui.onEdited(false); });
}
