// Wires the panels, the API client, the state and the renderer together.
import { api, openStream } from './api.js';
import { state, loadScenarioFromUrl, saveScenarioToUrl, newRun, applyEvent, currentProblem, runAt,
         scenarioDocument, applyScenarioDocument, applyWholeTree, streamWasThinned } from './state.js';
import { makeView, setMap, draw, toWorld } from './render.js';
import { makeView3d, setMap3d, draw3d } from './view3d.js';
import { drawGp, clearGp } from './gp_view.js';
import { makePlayback } from './playback.js';
import { drawPlots } from './plots.js';
import { renderResult } from './result_view.js';
import { legendItems, renderLegend } from './legend.js';
import { comparePlanners, renderCompareTable } from './compare.js';
import { initBenchView } from './bench_view.js';
import { buildParamsPanel } from './params_panel.js';
import { undo, redo, replaceMap, canUndo, canRedo, clearHistory, placePose } from './editor.js';
import { attachMapInput, pendingScene } from './map_input.js';
import { mapFromFiles } from './ros_map.js';
import { bindPanelSettings } from './ui_state.js';
import { download, exportTrajectoryJson, exportTrajectoryCsv, exportTree, exportPng } from './export.js';

const $ = (id) => document.getElementById(id);
const view = makeView($('canvas'));
const view3d = makeView3d($('view-3d'));  // shown for 3-D maps, above their top view
let config = null, models = [], planners = [], stream = null, redraw = 0;
let runStatus = '';      // the current run's state as the server last said it
let onModelChange = () => {};  // the parameters panel follows the model (bindScenarioControls)
const playback = makePlayback({ $, redraw: () => scheduleDraw(), paused: () => runStatus === 'paused', stepPlanner: () => control('step') });
let comparison = null;  // { results, colours, scene } of the last comparison, drawn until the next run

// What a run's answer depends on in the scene: the world, the robot and the poses. A run or
// comparison made in another scene is shown faded and marked, until planned again or undone
// back to; the key is recomputed when the scene changes, not every frame.
let scene = '';
const sceneKey = () => {
  const s = state.scenario;
  return JSON.stringify([s.map, s.customMap, s.model, s.start, s.goal, s.goalRadius]);
};
function sceneChanged() { scene = sceneKey(); }
const isStale = () => (state.run ? state.run.scene !== scene : comparison ? comparison.scene !== scene : false);

// Everything that describes a run or a comparison, gone: after another map or an upload
// nothing of it describes the scene any more. A run still going is cancelled.
function clearResults() {
  stream?.close();
  stream = null;
  if (state.run && !state.run.done) api.cancel(state.run.id).catch(() => {});
  state.run = null;
  comparison = null;
  playback.reset();
  setRunButtons(false, false);
  setExports(null);
  renderResult($('result'), null);
  $('caption').textContent = '';
  $('hint').hidden = true;
  drawPlots($('plots'), null);
  clearGp($('gp-caption'));
  $('compare-table').replaceChildren();
  scheduleDraw();
}

// The exports offer what the run shown has: its trajectory when it solved, its tree once done.
function setExports(run) {
  $('export-traj-json').disabled = $('export-traj-csv').disabled = !run?.done?.solved;
  $('export-tree').disabled = !run?.done;
}

function status(text) { $('status').textContent = text; }
// Keys go to the field being typed in (or the slider being moved), not to the shortcuts;
// a ticked checkbox keeps no keys.
function typing(ev) {
  const t = ev.target;
  return t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || (t.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'file'].includes(t.type));
}

// The robot's footprint drives along a solved trajectory on the trajectory's own clock
// (speeded up by the replay speed), looping while the run is shown live.
const footprint = {
  t0: performance.now(),
  timer: 0,
  index(run) {
    const traj = run?.done?.trajectory;
    if (!traj?.states?.length || !$('animate').checked) return null;
    const speed = (playback.rate().timeScale ?? 1) * 4;
    const k = Math.floor(((performance.now() - this.t0) / 1000) * speed / (traj.dt ?? 0.1)) % traj.states.length;
    if (!this.timer) this.timer = setTimeout(() => { this.timer = 0; scheduleDraw(); }, 33);
    return k;
  },
};
function scheduleDraw() {
  if (redraw) return;
  redraw = requestAnimationFrame(() => {
    redraw = 0;
    const cursor = playback.cursor();
    const run = state.run && cursor !== null ? runAt(state.run, cursor) : state.run;
    const stale = isStale();
    const shown = { ...state.scenario, robotRadius: state.mapInfo?.problem?.robot_radius,
                    goalRadiusShown: state.scenario.goalRadius ?? state.mapInfo?.problem?.goal_radius,
                    footprintAt: footprint.index(run), stale, ...pendingScene() };
    draw(view, shown, run, comparison);
    draw3d(view3d, shown, run, comparison);
    drawGp(run?.lastWindow, $('gp-caption'), models.find((m) => m.name === state.scenario.model));
    const b = view.bounds, planar = state.mapInfo?.dimension === 2;
    const pxPerMetre = b ? $('canvas').getBoundingClientRect().width / (b.max[0] - b.min[0]) : 0;
    renderLegend($('legend'), legendItems({ builtInPicture: !state.scenario.customMap, planar, start: shown.start, goal: shown.goal,
                                            goalRadius: shown.goalRadiusShown, robotRadius: shown.robotRadius,
                                            footprint: shown.footprintAt != null }, run, pxPerMetre));
    $('stale').hidden = !stale;
    syncAltitudes();
    $('undo').disabled = !canUndo();
    $('redo').disabled = !canRedo();
    playback.update();
  });
}

function fill(select, items, value) {
  select.replaceChildren(...items.map((v) => Object.assign(document.createElement('option'), { value: v, textContent: v })));
  if (items.includes(value)) select.value = value;
}

async function loadMap(name) {
  state.mapInfo = await api.map(name);
  // ROS maps (or vector maps over one) are edited, and start and goal checked, by their cells.
  const m = state.mapInfo.map;
  if (m?.format === 'ros-yaml' || typeof m?.occupancy === 'string') state.mapInfo.occupancyMap = await api.occupancy(name);
  const dim = state.mapInfo.dimension;
  // Our own models; Dynobench's systems (default_for_maps false) plan their own problems.
  const fitting = models.filter((m) => m.position_dim === dim && m.default_for_maps !== false).map((m) => m.name);
  if (state.scenario.model && !fitting.includes(state.scenario.model))
    state.ignored.push(`model ${state.scenario.model} (${name} takes ${fitting.join(' or ')})`);
  fill($('model'), fitting, state.scenario.model);
  state.scenario.model = $('model').value;
  onModelChange();
  $('map-description').textContent = state.mapInfo.description ?? '';
  // 3-D maps are edited in their files: the drawing tools are offered for planar maps only,
  // and the start's and goal's altitudes get fields of their own.
  const planar = dim === 2;
  for (const o of $('tool').querySelectorAll('option[data-planar]')) o.disabled = !planar;
  if ($('tool').selectedOptions[0]?.disabled || (!planar && state.scenario.tool)) {
    $('tool').value = 'place';
    state.scenario.tool = '';
    $('tool').dispatchEvent(new Event('change'));
  }
  $('tool').title = planar ? '' : 'a 3-D map is edited in its file; here the start and goal can be placed';
  $('altitudes').hidden = planar;
  const p = state.mapInfo.problem;
  $('time-limit').placeholder = p?.time_limit_s ?? '';  // what an empty field means
  if (p && !state.scenario.start) state.scenario.start = p.start;
  if (p && !state.scenario.goal) state.scenario.goal = p.goal;
  builtInImage = new Image();
  builtInImage.src = state.mapInfo.image_url;
  await builtInImage.decode();
  fitView();
  await setMap3d(view3d, state.mapInfo);
  saveScenarioToUrl();
  scheduleDraw();
}

// The start's and goal's altitudes on a 3-D map, shown unless being typed in.
function syncAltitudes() {
  if ($('altitudes').hidden) return;
  for (const [id, pose] of [['start-z', state.scenario.start], ['goal-z', state.scenario.goal]])
    if (document.activeElement !== $(id)) $(id).value = pose?.[2] ?? '';
}
function bindAltitudes() {
  for (const [id, kind] of [['start-z', 'start'], ['goal-z', 'goal']]) {
    $(id).onchange = () => {
      const z = Number($(id).value), b = state.mapInfo.bounds, pose = state.scenario[kind];
      if (!pose || $(id).value === '' || !(z > b.min[2] && z < b.max[2])) {
        status(`${kind} altitude refused: give a height between ${b.min[2]} and ${b.max[2]} m`);
        syncAltitudes();
        return;
      }
      placePose(kind, [pose[0], pose[1], z, ...pose.slice(3)]);
      status(`${kind} altitude set to ${z} m`);
      sceneChanged();
      saveScenarioToUrl();
      scheduleDraw();
    };
  }
}

// The view spans the edited or uploaded map's extent, else the built-in map's (whose picture
// is drawn when there is no edited map).
let builtInImage = null;
function fitView() {
  setMap(view, builtInImage, state.scenario.customMap?.bounds ?? state.mapInfo.bounds);
}

function setRunButtons(active, pausable, paused = false) {
  for (const id of ['play-pause', 'step', 'cancel']) $(id).disabled = !active;
  if (!pausable) for (const id of ['play-pause', 'step']) $(id).disabled = true;
  $('play-pause').textContent = paused ? 'Resume' : 'Pause';
  $('step').disabled = $('step').disabled || !paused;
}

// One run per page: a run still going would take the cores from the new one. Presses of Plan
// queue behind the run being started, and only the latest press plans: nine quick presses
// start at most two runs and leave one.
let planPresses = 0, planQueue = Promise.resolve();
function plan(options = {}) {
  if ($('plan').disabled) return planQueue;  // a comparison is running
  const press = ++planPresses;
  planQueue = planQueue.then(() => (press === planPresses ? startPlan(options) : null));
  return planQueue;
}

function describeDone(id, d) {
  const paused = d.paused_s > 0.05 ? ` (paused ${d.paused_s.toFixed(1)} s)` : '';
  // The text ends in "solved" or "failed" (tests and screen readers rely on it).
  return `run ${id}: ${d.status}, planned in ${(d.planning_time_s ?? 0).toFixed(3)} s${paused}, ${d.solved ? 'solved' : 'failed'}`;
}

// thenAt: the timeline position to show once the run is done (a shared link's `at`).
async function startPlan({ thenAt = null } = {}) {
  clearResults();
  try {
    const run = await api.startRun(currentProblem());
    newRun(run.id);
    state.run.scene = sceneKey();
    playback.setCursor(null);
    // The server says which planners can pause and step (GET /api/planners).
    const pausable = planners.find((p) => p.name === state.scenario.planner)?.supports_pause ?? false;
    setRunButtons(true, pausable, state.scenario.paused);
    status(`run ${run.id}: ${run.status}`);
    runStatus = state.scenario.paused ? 'paused' : 'running';
    stream = openStream(config.ws_url, run.id, (m) => {
      if (state.run?.id !== run.id) return;  // a message of the run before, still in flight
      applyEvent(m);
      // Said before planning: no way to the goal is wide enough for the robot.
      if (m.type === 'notice' && m.code === 'goal_unreachable') {
        $('hint').textContent = `Hint: ${m.message}.`;
        $('hint').hidden = false;
      }
      if (m.type !== 'done') status(`run ${run.id}: ${runStatus}, ${state.run.events.length} events`);
      if (m.type === 'done') {
        footprint.t0 = performance.now();
        setRunButtons(false, false);
        setExports(state.run);
        drawPlots($('plots'), m.solved ? m.trajectory : null);
        status(describeDone(run.id, m));
        renderResult($('result'), m);
        if (thenAt !== null) playback.setCursor(thenAt < state.run.events.length ? thenAt : null);
        if (streamWasThinned(state.run))
          api.tree(run.id).then((t) => { if (state.run?.id === t.id) { applyWholeTree(t.workers); scheduleDraw(); } }).catch(() => {});
      }
      scheduleDraw();
    });
  } catch (e) {
    status(`error: ${e.message}`);
  }
}

async function control(action) {
  const run = state.run;
  if (!run || run.done) return;
  if (action === 'play-pause') action = $('play-pause').textContent === 'Pause' ? 'pause' : 'resume';
  // Resuming or stepping follows the run live again, wherever the timeline was left.
  if (action !== 'pause' && playback.cursor() !== null) {
    playback.stop();
    playback.setCursor(null);
  }
  if (action === 'cancel') {
    // Said at once; "cancelled" follows when the planner has stopped and the stream ends.
    setRunButtons(false, false);
    runStatus = 'cancelling';
    status(`run ${run.id}: cancelling, ${run.events.length} events`);
  }
  try {
    const s = action === 'cancel' ? await api.cancel(run.id) : await api.control(run.id, action);
    if (state.run === run && !run.done && action !== 'cancel') {
      runStatus = s.status;
      setRunButtons(true, true, s.status === 'paused');
      status(`run ${s.id}: ${s.status}, ${run.events.length} events`);
    }
  } catch (e) {
    status(`error: ${e.message}`);
  }
}

async function init() {
  loadScenarioFromUrl();
  initBenchView();  // needs no server, only the scenario's metric and environment filter
  // All at once: the page is ready in one round trip, not two (bench/studio_render.mjs).
  let maps;
  [config, models, maps, planners] = await Promise.all([api.config(), api.models(), api.maps(), api.planners()]);
  const known = (what, names, value) => {
    if (!names.includes(value)) state.ignored.push(`${what} ${value} (there is no such ${what}; showing ${names[0]})`);
  };
  known('map', maps.map((m) => m.name), state.scenario.map);
  known('planner', planners.map((p) => p.name), state.scenario.planner);
  fill($('map'), maps.map((m) => m.name), state.scenario.map);
  fill($('planner'), planners.map((p) => p.name), state.scenario.planner);
  state.scenario.planner = $('planner').value;
  const own = planners.find((p) => p.name === state.scenario.planner).params.map((p) => p.name);
  for (const k of Object.keys(state.scenario.params))
    if (!own.includes(k)) {
      state.ignored.push(`p.${k} (not a parameter of ${state.scenario.planner})`);
      delete state.scenario.params[k];
    }
  $('seed').value = state.scenario.seed;
  $('time-limit').value = state.scenario.timeLimit ?? '';
  $('deterministic').checked = state.scenario.deterministic;
  $('paused').checked = state.scenario.paused;
  state.scenario.map = $('map').value;
  await loadMap(state.scenario.map);
  sceneChanged();
  saveScenarioToUrl();  // the link as loaded, without what was ignored
  status(state.ignored.length ? `ready; ignored from the link: ${state.ignored.join('; ')}` : 'ready');
  bindScenarioControls();
  bindFilesAndExports();
  bindComparison();
  bindRunControls();
  bindMapEditing();
  bindAltitudes();
  resumeSharedLink();
}

// Map, model, planner, parameters, seed and the run's options: each change goes to the URL.
function bindScenarioControls() {
  $('map').onchange = async () => {
    Object.assign(state.scenario, { map: $('map').value, start: null, goal: null, goalRadius: null, model: '', customMap: null });
    clearHistory();  // another map's edits must not be undone into this one
    clearResults();
    await loadMap(state.scenario.map);
    sceneChanged();
    status('ready');
  };
  const rebuildParams = () =>
    buildParamsPanel($('params'), planners.find((p) => p.name === state.scenario.planner), state.scenario.params, saveScenarioToUrl,
                     { model: models.find((m) => m.name === state.scenario.model), maxWorkers: config.limits?.max_workers, say: status });
  rebuildParams();
  onModelChange = rebuildParams;
  $('model').onchange = () => { state.scenario.model = $('model').value; rebuildParams(); sceneChanged(); saveScenarioToUrl(); scheduleDraw(); };
  $('planner').onchange = () => {
    state.scenario.planner = $('planner').value;
    state.scenario.params = {};  // parameters belong to a planner
    rebuildParams();
    saveScenarioToUrl();
  };
  $('seed').onchange = () => { state.scenario.seed = Number($('seed').value) || 0; saveScenarioToUrl(); };
  $('time-limit').onchange = () => {
    const v = Number($('time-limit').value);
    state.scenario.timeLimit = $('time-limit').value !== '' && v > 0 ? v : null;
    $('time-limit').value = state.scenario.timeLimit ?? '';
    saveScenarioToUrl();
  };
  for (const id of ['deterministic', 'paused']) $(id).onchange = () => { state.scenario[id] = $(id).checked; saveScenarioToUrl(); };
}

// Exports of the run, and scenarios saved to and loaded from a file.
function bindFilesAndExports() {
  $('export-traj-json').onclick = () => exportTrajectoryJson(state.run.done.trajectory, state.run.id);
  $('export-traj-csv').onclick = () =>
    exportTrajectoryCsv(state.run.done.trajectory, state.run.id, models.find((m) => m.name === state.run.done.trajectory.model));
  $('export-tree').onclick = () => exportTree(state.run.id);
  $('save-scenario').onclick = () => {
    download(`scenario-${state.scenario.map}.json`, new Blob([JSON.stringify(scenarioDocument(), null, 1)], { type: 'application/json' }));
  };
  $('load-scenario').onchange = async () => {
    const file = $('load-scenario').files[0];
    if (!file) return;
    try {
      applyScenarioDocument(JSON.parse(await file.text()));
      // The URL is the scenario: reload the page on it, so every panel starts from it.
      saveScenarioToUrl();
      location.reload();
    } catch (e) {
      status(`error: ${e.message}`);
    }
  };
  $('export-png').onclick = () => exportPng($('canvas'), `${state.scenario.map}-${state.run?.id ?? 'map'}`);
}

// Compare: a checkbox per planner (ours and RRT ticked), then one plan each.
function bindComparison() {
  for (const p of planners) {
    const label = document.createElement('label');
    const box = Object.assign(document.createElement('input'), { type: 'checkbox', value: p.name, checked: ['bowconnect', 'bow', 'rrt'].includes(p.name) });
    box.dataset.compare = p.name;
    label.append(box, p.name);
    $('compare-planners').append(label);
  }
  bindPanelSettings({ tool: $('tool'), brush: $('brush'), speed: $('replay-speed'), animate: $('animate'),
                      compareBoxes: () => [...document.querySelectorAll('#compare-planners input')] });
  // One comparison at a time, cancellable; Plan waits for it (both would share the cores).
  let comparing = null;
  $('compare-run').onclick = async () => {
    if (comparing) return comparing.abort();
    const chosen = [...document.querySelectorAll('#compare-planners input:checked')].map((b) => b.value);
    if (!chosen.length) return status('tick at least one planner to compare');
    clearResults();
    comparing = new AbortController();
    $('compare-run').textContent = 'Cancel comparison';
    $('plan').disabled = true;
    const at = sceneKey();
    const results = await comparePlanners(currentProblem(), chosen, (name) => status(`comparing: ${name}…`), { signal: comparing.signal });
    const cancelled = comparing.signal.aborted;
    comparing = null;
    $('compare-run').textContent = 'Compare';
    $('plan').disabled = false;
    comparison = { results, scene: at };
    renderCompareTable($('compare-table'), results);
    status(cancelled ? `comparison cancelled after ${results.length} of ${chosen.length} planners` : `compared ${results.length} planners`);
    scheduleDraw();
  };
}

// Plan, pause, step, cancel, replay and the timeline, by button and by key.
function bindRunControls() {
  $('plan').onclick = plan;
  playback.bind();
  document.addEventListener('keydown', (ev) => {
    if (typing(ev) || ev.ctrlKey || ev.metaKey) return;
    if (ev.key === ' ') { ev.preventDefault(); playback.toggle(); }
    else if (ev.key === 'ArrowRight') playback.step(1);
    else if (ev.key === 'ArrowLeft') playback.step(-1);
    else if (ev.key === 'p') plan();
    else if (ev.key === 's' && !$('step').disabled) control('step');
    else if (ev.key === 'k' && !$('play-pause').disabled) control('play-pause');
  });
  for (const a of ['play-pause', 'step', 'cancel']) $(a).onclick = () => control(a);
}

// Whether a pose lies strictly inside a map's planar bounds.
const onMap = (b, p) => Boolean(p) && p[0] > b.min[0] && p[0] < b.max[0] && p[1] > b.min[1] && p[1] < b.max[1];

// Obstacles drawn, uploaded, undone and reverted.
function bindMapEditing() {
  const edited = (changed = true) => {
    if (changed) {
      sceneChanged();
      saveScenarioToUrl();
    }
    scheduleDraw();
  };
  attachMapInput({ canvas: $('canvas'), view, tool: $('tool'), brush: $('brush'), onEdited: edited, say: status });
  $('upload-map').onchange = async () => {
    try {
      replaceMap(await mapFromFiles($('upload-map').files));
      const b = state.scenario.customMap.bounds;
      fitView();
      // A pose off the new map would only earn a 422 on Plan: ask for new ones instead.
      if (!onMap(b, state.scenario.start)) state.scenario.start = null;
      if (!onMap(b, state.scenario.goal)) state.scenario.goal = null;
      clearResults();
      status(state.scenario.start && state.scenario.goal ? 'map uploaded' : 'map uploaded: click to place the start, shift-click the goal');
      edited();
    } catch (e) {
      status(`upload refused: ${e.message}`);
    }
    $('upload-map').value = '';
  };
  // Undo and redo may cross an upload: the view follows the map's extent.
  const undone = (done) => { if (done) { fitView(); edited(); } };
  $('undo').onclick = () => undone(undo());
  $('redo').onclick = () => undone(redo());
  $('revert').onclick = () => {
    if (!state.scenario.customMap) return;
    replaceMap(null);  // undoable, like any edit
    // Poses an upload left off (or outside) the built-in map are the map's own again.
    const b = state.mapInfo.bounds, p = state.mapInfo.problem;
    if (!onMap(b, state.scenario.start)) state.scenario.start = p?.start ?? null;
    if (!onMap(b, state.scenario.goal)) state.scenario.goal = p?.goal ?? null;
    fitView();
    edited();
  };
  document.addEventListener('keydown', (ev) => {
    if (!(ev.ctrlKey || ev.metaKey) || ev.target.tagName === 'INPUT') return;
    if (ev.key === 'z') { ev.preventDefault(); undone(undo()); }
    if (ev.key === 'y') { ev.preventDefault(); undone(redo()); }
  });
}

// A link with a timeline position replays its run (the same run, when deterministic).
function resumeSharedLink() {
  if (state.scenario.at !== null) {
    if (state.scenario.deterministic) plan({ thenAt: state.scenario.at });
    else playback.setCursor(null);
  }
}

init().catch((e) => status(`error: ${e.message}`));
