// The scenario (what the URL shares) and the events of the current run.
const KEYS = ['map', 'model', 'planner', 'seed', 'deterministic', 'paused', 'start', 'goal', 'goalRadius', 'custom'];
// Planner parameters travel as p.<name>=<value>.
const PARAM_PREFIX = 'p.';

export const state = {
  scenario: { map: 'bugtrap', model: '', planner: 'bowconnect', seed: 1, deterministic: false, paused: false,
              start: null, goal: null, goalRadius: null, params: {}, customMap: null },
  mapInfo: null,        // GET /api/maps/{name}
  run: null,            // { id, events: [], trees: Map(worker -> {direction, edges}), solution, done }
};

// The scenario is mirrored in the URL's query, so a view can be shared as a link.
export function loadScenarioFromUrl() {
  const q = new URLSearchParams(location.search);
  for (const [k, v] of q) if (k.startsWith(PARAM_PREFIX)) state.scenario.params[k.slice(PARAM_PREFIX.length)] = JSON.parse(v);
  for (const k of KEYS) {
    if (!q.has(k)) continue;
    const v = q.get(k);
    if (k === 'seed') state.scenario.seed = Number(v) || 0;
    else if (k === 'goalRadius') state.scenario.goalRadius = Number(v) || null;
    else if (k === 'deterministic' || k === 'paused') state.scenario[k] = v === 'true';
    else if (k === 'start' || k === 'goal') state.scenario[k] = v.split(',').map(Number);
    else if (k === 'custom') state.scenario.customMap = JSON.parse(v);
    else state.scenario[k] = v;
  }
}

export function saveScenarioToUrl() {
  const q = new URLSearchParams();
  for (const k of KEYS) {
    const v = k === 'custom' ? (state.scenario.customMap && JSON.stringify(state.scenario.customMap)) : state.scenario[k];
    if (v === null || v === '' || v === undefined) continue;
    q.set(k, Array.isArray(v) ? v.map((x) => +x.toFixed(3)).join(',') : String(v));
  }
  for (const [k, v] of Object.entries(state.scenario.params)) q.set(PARAM_PREFIX + k, JSON.stringify(v));
  history.replaceState(null, '', `${location.pathname}?${q}`);
}

export function newRun(id) {
  state.run = { id, events: [], trees: new Map(), windows: 0, lastWindow: null, solution: null, done: null };
}

// Folds one stream message into the run (the live view).
export function applyEvent(m) {
  const run = state.run;
  if (!run) return;
  run.events.push(m);
  fold(run, m);
}

// The run as it stood after its first `count` events: the timeline's view. Every event
// carries its time, so a position on the timeline is an event count.
export function runAt(run, count) {
  const view = { id: run.id, events: run.events, trees: new Map(), windows: 0, lastWindow: null, solution: null, done: null };
  for (let i = 0; i < Math.min(count, run.events.length); i++) fold(view, run.events[i]);
  return view;
}

function fold(run, m) {
  if (m.type === 'tree') {
    if (!run.trees.has(m.worker)) run.trees.set(m.worker, { direction: m.direction, edges: [] });
    run.trees.get(m.worker).edges.push(...m.edges);
  } else if (m.type === 'window') {
    run.windows += 1;
    if (m.grid) run.lastWindow = m;
  }
  else if (m.type === 'solution') run.solution = m.positions;
  else if (m.type === 'done') run.done = m;
}

// The problem the current scenario describes, for the API.
export function currentProblem() {
  const s = state.scenario;
  const base = state.mapInfo?.problem ?? {};
  // An edited world goes inline; otherwise the built-in map by name.
  const p = { ...base, map: s.customMap ?? s.map, planner: s.planner, seed: s.seed };
  if (s.model) p.model = s.model;
  if (s.start) p.start = s.start;
  if (s.goal) p.goal = s.goal;
  if (s.goalRadius) p.goal_radius = s.goalRadius;
  p.params = { ...(base.params ?? {}), ...s.params, deterministic: s.deterministic };
  if (s.paused) p.paused = true;
  return p;
}

// A saved scenario: everything the URL holds, plus the problem the server would be sent.
export function scenarioDocument() {
  return { format: 'bowconnect-studio-scenario', version: 1, scenario: structuredClone(state.scenario), problem: currentProblem() };
}

// Reads a saved scenario back; throws with a message a person can act on.
export function applyScenarioDocument(doc) {
  if (!doc || doc.format !== 'bowconnect-studio-scenario' || typeof doc.scenario !== 'object')
    throw new Error('not a saved studio scenario (expected {"format": "bowconnect-studio-scenario", ...})');
  const s = doc.scenario;
  state.scenario = { ...state.scenario, ...s, params: { ...(s.params ?? {}) } };
}
