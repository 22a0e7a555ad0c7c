// The scenario (what the URL shares) and the events of the current run.
// benchMetric and benchEnv are the benchmark view's (bench_view.js): '' is its default. The
// rest of the panel's state travels too, so a shared link opens the studio as it was left:
// the edit tool and brush, the replay speed, the robot animation, the planners ticked for
// comparison, and `at`, the timeline position (a deterministic run is replayed up to it).
const KEYS = ['map', 'model', 'planner', 'seed', 'timeLimit', 'deterministic', 'paused', 'start', 'goal', 'goalRadius', 'custom',
              'benchMetric', 'benchEnv', 'tool', 'brush', 'speed', 'still', 'compare', 'at'];
// Planner parameters travel as p.<name>=<value>.
const CONNECTIONS_SHOWN = 40;
const PARAM_PREFIX = 'p.';

export const state = {
  // timeLimit: seconds, or null for the map's own problem's time_limit_s.
  scenario: { map: 'bugtrap', model: '', planner: 'bowconnect', seed: 1, timeLimit: null, deterministic: false, paused: false,
              start: null, goal: null, goalRadius: null, params: {}, customMap: null, benchMetric: '', benchEnv: '',
              tool: '', brush: null, speed: '', still: false, compare: '', at: null },
  mapInfo: null,        // GET /api/maps/{name}
  ignored: [],          // what the page's link held that could not be used, with reasons
  run: null,            // { id, events: [], trees: Map(worker -> {direction, edges}), solution, done }
};

// The scenario is mirrored in the URL's query, so a view can be shared as a link. What a link
// holds that cannot be used (a typo, a link cut short) is left out and listed in
// state.ignored, for the page to say; everything valid in it still loads.
export function loadScenarioFromUrl() {
  state.ignored = [];
  scenarioFromQuery(location.search, state.scenario, state.ignored);
}

export function saveScenarioToUrl() {
  history.replaceState(null, '', `${location.pathname}?${scenarioToQuery(state.scenario)}`);
}

const finite = (x) => typeof x === 'number' && Number.isFinite(x);
const numberList = (v) => (v.trim() === '' ? [] : v.split(',').map((t) => (t.trim() === '' ? NaN : Number(t))));
const short = (v) => (v.length > 40 ? `${v.slice(0, 37)}...` : v);

// Each key's reading: its value, or undefined with a reason pushed to `why`.
const READERS = {
  seed: (v) => (/^\d+$/.test(v) ? Number(v) : 'not a whole number of 0 or more'),
  goalRadius: (v) => (Number(v) > 0 ? Number(v) : 'not a positive number'),
  brush: (v) => (Number(v) > 0 ? Number(v) : 'not a positive number'),
  timeLimit: (v) => (Number(v) > 0 ? Number(v) : 'not a positive number of seconds'),
  at: (v) => (/^\d+$/.test(v) ? Number(v) : 'not an event count'),
  deterministic: (v) => (v === 'true' || v === 'false' ? v === 'true' : 'not true or false'),
  paused: (v) => (v === 'true' || v === 'false' ? v === 'true' : 'not true or false'),
  still: (v) => (v === 'true' || v === 'false' ? v === 'true' : 'not true or false'),
  start: (v) => { const p = numberList(v); return p.length >= 2 && p.length <= 4 && p.every(finite) ? p : 'not 2 to 4 numbers'; },
  goal: (v) => { const p = numberList(v); return p.length >= 2 && p.length <= 3 && p.every(finite) ? p : 'not 2 or 3 numbers'; },
  custom: (v) => {
    try {
      const m = JSON.parse(v);
      if (m && typeof m === 'object' && !Array.isArray(m)) return m;  // the server says what else is wrong
    } catch { /* said below */ }
    return 'cut short or not a map';
  },
};

// Reads a query string into `scenario` (only the keys it holds, and only valid values);
// returns `scenario`. `ignored` collects what was left out, each with its reason.
export function scenarioFromQuery(search, scenario, ignored = []) {
  const q = new URLSearchParams(search);
  for (const [k, v] of q) {
    if (!k.startsWith(PARAM_PREFIX)) continue;
    let value;
    try { value = JSON.parse(v); } catch { value = undefined; }
    if (finite(value) || typeof value === 'boolean') scenario.params[k.slice(PARAM_PREFIX.length)] = value;
    else ignored.push(`${k}=${short(v)} (not a number or true/false)`);
  }
  for (const k of KEYS) {
    if (!q.has(k)) continue;
    const v = q.get(k);
    const read = READERS[k];
    const value = read ? read(v) : v;
    if (read && typeof value === 'string') {
      ignored.push(k === 'custom' ? `the edited map (custom=, ${v.length} characters: ${value}; showing the built-in map)` : `${k}=${short(v)} (${value})`);
      continue;
    }
    if (k === 'custom') scenario.customMap = value;
    else scenario[k] = value;
  }
  return scenario;
}

// The query string for `scenario`. Numbers are written exactly (the shortest text that reads
// back the same double): a rounded start would be another problem, hence another run, and a
// link must reproduce its run. Placing by hand rounds poses to the millimetre instead.
export function scenarioToQuery(scenario) {
  const q = new URLSearchParams();
  for (const k of KEYS) {
    const v = k === 'custom' ? (scenario.customMap && JSON.stringify(scenario.customMap)) : scenario[k];
    if (v === null || v === '' || v === undefined || (k === 'still' && !v)) continue;
    q.set(k, Array.isArray(v) ? v.map(String).join(',') : String(v));
  }
  for (const [k, v] of Object.entries(scenario.params)) q.set(PARAM_PREFIX + k, JSON.stringify(v));
  return q.toString();
}

// The whole tree of a run whose stream left edges out (a "tree_thinned" notice), from
// GET /api/runs/{id}/tree: the live view then shows every edge once the run is done.
export function applyWholeTree(workers) {
  if (!state.run) return;
  state.run.trees = new Map(workers.map((w) => [w.worker, { direction: w.direction, edges: w.edges }]));
}

export const streamWasThinned = (run) => run?.events.some((e) => e.type === 'notice' && e.code === 'tree_thinned') ?? false;

export function newRun(id) {
  state.run = { id, events: [], trees: new Map(), windows: 0, lastWindow: null, connections: [], solution: null, done: null };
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
  const view = { id: run.id, events: run.events, trees: new Map(), windows: 0, lastWindow: null, connections: [], solution: null, done: null };
  for (let i = 0; i < Math.min(count, run.events.length); i++) fold(view, run.events[i]);
  return view;
}

function fold(run, m) {
  if (m.type === 'tree') {
    if (!run.trees.has(m.worker)) run.trees.set(m.worker, { direction: m.direction, edges: [] });
    run.trees.get(m.worker).edges.push(...m.edges);
  } else if (m.type === 'window') {
    run.windows += 1 + (m.skipped ?? 0);  // the stream samples windows; "skipped" counts the rest
    if (m.grid) run.lastWindow = m;
  }
  else if (m.type === 'connection') {
    // The recent attempts are drawn; older ones would only hide the trees.
    run.connections.push(m);
    if (run.connections.length > CONNECTIONS_SHOWN) run.connections.shift();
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
  if (s.timeLimit) p.time_limit_s = s.timeLimit;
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
  // typeof null is 'object': a null scenario must be refused here, not fail on s.params below.
  const s = doc?.scenario;
  if (!doc || doc.format !== 'bowconnect-studio-scenario' || !s || typeof s !== 'object' || Array.isArray(s))
    throw new Error('not a saved studio scenario (expected {"format": "bowconnect-studio-scenario", ...})');
  state.scenario = { ...state.scenario, ...s, params: { ...(s.params ?? {}) } };
  // A scenario written before the time limit was a field, or by hand: its problem's limit holds.
  const limit = Number(doc.problem?.time_limit_s);
  if (s.timeLimit === undefined && limit > 0) state.scenario.timeLimit = limit;
}
