// `bowconnect bench` results (runs.jsonl) read and summarised in the browser, the way
// planner/benchmark/results_summary.cpp does it for table.md, so the studio's numbers match
// the reports. Pure: no DOM, so Node's test runner checks it (tests/web/unit/).

// What the view can plot. `better` picks the bold cell; time spans four decades, so log.
export const METRICS = [
  { id: 'time', label: 'median time', unit: 's', field: 'time_s', better: 'low', log: true, digits: 3 },
  { id: 'length', label: 'median length', unit: 'm', field: 'length_m', better: 'low', digits: 3 },
  { id: 'success', label: 'success', unit: '%', better: 'high', digits: 1 },
  { id: 'speed', label: 'median avg speed', unit: 'm/s', field: 'avg_speed', better: 'high', digits: 3 },
  { id: 'jerk', label: 'median avg jerk', unit: 'm/s³', field: 'avg_jerk', better: 'low', digits: 4 },
];
export const metricById = (id) => METRICS.find((m) => m.id === id) ?? METRICS[0];

const isNum = (x) => typeof x === 'number' && Number.isFinite(x);
const isRecord = (j) => j !== null && typeof j === 'object' && !Array.isArray(j) && typeof j.id === 'string';

// One file's text: JSON lines (runs.jsonl), or a whole JSON document (an array of runs, or
// one run). Bad lines become problems a person can find (file and line number); the good
// lines are kept, as the bench's own reader does.
export function parseRuns(text, file = 'file') {
  const runs = [], problems = [];
  let whole;
  try { whole = JSON.parse(text); } catch { whole = undefined; }
  if (whole !== undefined && (Array.isArray(whole) || isRecord(whole))) {
    const items = Array.isArray(whole) ? whole : [whole];
    // summary.json has no runs to take medians of, and table.md's numbers come from runs.jsonl.
    if (items.length && items.every((x) => x && Array.isArray(x.planners) && !('id' in x)))
      return { runs, problems: [`${file}: this is a summary (summary.json), not runs; load the runs.jsonl beside it`] };
    items.forEach((x, i) => (isRecord(x) ? runs.push(x) : problems.push(`${file}: item ${i + 1}: not a run record (no "id")`)));
    return { runs, problems };
  }
  text.split('\n').forEach((raw, i) => {
    const line = raw.trim();
    if (!line) return;
    let j;
    try {
      j = JSON.parse(line);
    } catch (e) {
      problems.push(`${file}: line ${i + 1}: not JSON (${e.message})`);
      return;
    }
    if (isRecord(j)) runs.push(j);
    else problems.push(`${file}: line ${i + 1}: not a run record (no "id")`);
  });
  return { runs, problems };
}

// Several files read as one results file, in order. The first record of an id wins, as in
// `bowconnect bench` (cli/bench_command.cpp unique_records): a killed run's late record, or
// a rerun's, never replaces the one the reports were made from.
export function mergeRuns(files) {
  const byId = new Map(), problems = [];
  let duplicates = 0;
  for (const { name, text } of files) {
    const r = parseRuns(text, name);
    problems.push(...r.problems);
    for (const run of r.runs) {
      if (byId.has(run.id)) duplicates++;
      else byId.set(run.id, run);
    }
  }
  return { runs: [...byId.values()], problems, duplicates };
}

export function median(values) {
  const v = values.filter(isNum).sort((a, b) => a - b);
  if (!v.length) return null;
  const n = v.length;
  return n % 2 ? v[(n - 1) / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Per environment and model (in order of first appearance), per planner (in the order
// planners first appear anywhere, so every chart lists them alike): counts and medians over
// the solved runs. A missing number is unknown, so it is left out rather than read as 0.
export function summarise(runs) {
  const envs = [], planners = [];
  const envAt = new Map(), groups = new Map();
  for (const r of runs) {
    const key = JSON.stringify([r.environment ?? '', r.model ?? '']);
    if (!envAt.has(key)) {
      envAt.set(key, envs.length);
      envs.push({ environment: r.environment ?? '', model: r.model ?? '', planners: [] });
    }
    if (!planners.includes(r.planner ?? '')) planners.push(r.planner ?? '');
    const g = JSON.stringify([r.environment ?? '', r.model ?? '', r.planner ?? '']);
    if (!groups.has(g)) groups.set(g, []);
    groups.get(g).push(r);
  }
  for (const e of envs)
    for (const planner of planners) {
      const rs = groups.get(JSON.stringify([e.environment, e.model, planner]));
      if (rs) e.planners.push(plannerSummary(planner, rs));
    }
  return { environments: envs, planners };
}

function plannerSummary(planner, rs) {
  const solved = rs.filter((r) => r.solved === true);
  const s = {
    planner, runs: rs.length, solved: solved.length,
    verified: solved.filter((r) => r.verified_feasible === true).length,
    // Solved but not passing our own checker: the count the view must not let pass unseen.
    infeasible: solved.filter((r) => r.verified_feasible !== true).map((r) => r.id),
    crashed: rs.filter((r) => 'error' in r).length,
    successPercent: rs.length ? (100 * solved.length) / rs.length : 0,
    medianFirstSolution: median(solved.map((r) => r.first_solution_time_s)),
    // Failures at their time limit, so a planner cannot look fast by failing (speedup.md).
    censoredMedianTime: median(rs.map((r) => (r.solved === true ? r.time_s : isNum(r.time_limit_s) ? r.time_limit_s : r.time_s))),
    median: {},
  };
  for (const m of METRICS) if (m.field) s.median[m.id] = median(solved.map((r) => r[m.field]));
  return s;
}

// The number a chart bar and a table cell show; null where the planner solved nothing.
export function metricValue(p, metricId) {
  if (!p) return null;
  return metricId === 'success' ? p.successPercent : p.median[metricId] ?? null;
}

// The best value of one environment and model, for the bold cell.
export function bestValue(env, metricId) {
  const m = metricById(metricId);
  const vs = env.planners.map((p) => metricValue(p, metricId)).filter(isNum);
  if (!vs.length) return null;
  return m.better === 'low' ? Math.min(...vs) : Math.max(...vs);
}

// Solved runs that our own checker did not pass, over every loaded run.
export function feasibility(summary) {
  let solved = 0, verified = 0;
  const infeasible = [];
  for (const e of summary.environments)
    for (const p of e.planners) {
      solved += p.solved;
      verified += p.verified;
      infeasible.push(...p.infeasible);
    }
  return { solved, verified, infeasible };
}

export const environmentNames = (summary) => [...new Set(summary.environments.map((e) => e.environment))];

// '' is every environment.
export const filterEnvironments = (summary, env) =>
  env ? summary.environments.filter((e) => e.environment === env) : summary.environments;

export function formatValue(v, metricId) {
  if (!isNum(v)) return '—';
  const m = metricById(metricId);
  return v.toFixed(m.digits) + (m.id === 'success' ? '%' : '');
}
