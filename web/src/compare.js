// Comparing planners on the current scenario: one run per planner, in turn (the OMPL
// baselines included, each with its own time budget), a table of the answers' metrics and
// time limits, and their trajectories overlaid on the map in each planner's colour.
import { api } from './api.js';

// Each planner keeps one colour wherever it is drawn: the comparison's overlay and table and
// the benchmark view's charts. Planners the palette does not name get the spare colours.
const PLANNER_COLOURS = { bowconnect: '#1f77b4', bow: '#ff7f0e', rrt: '#2ca02c', sst: '#9467bd', est: '#8c564b',
                          kpiece: '#e377c2', pdst: '#7f7f7f' };
const SPARE_COLOURS = ['#bcbd22', '#17becf', '#393b79', '#8c6d31', '#843c39'];
export function plannerColour(name) {
  if (PLANNER_COLOURS[name]) return PLANNER_COLOURS[name];
  let h = 0;
  for (const ch of String(name)) h = (h * 31 + ch.codePointAt(0)) >>> 0;
  return SPARE_COLOURS[h % SPARE_COLOURS.length];
}

// The problem as `name` is sent it.
export function compareProblem(problem, name) {
  const p = { ...problem, planner: name };
  delete p.paused;
  const ours = ['bowconnect', 'bow'].includes(name);
  // Baselines take the problem's baseline budget when it has one, as in the benchmark.
  if (!ours && p.baseline_time_limit_s) p.time_limit_s = p.baseline_time_limit_s;
  // Parameters belong to their planner: only ours share the BOW table.
  if (!ours) p.params = {};
  return p;
}

// One run per planner, in turn (side by side they would share the cores and their times
// would mean nothing). Each answer is the run's final status (GET /api/runs/{id}): solved or
// not, its trajectory, time and time limit. `signal` (an AbortSignal) cancels the planner
// running and skips the rest; what finished is kept.
export async function comparePlanners(problem, planners, onProgress, { signal = null, pollMs = 100 } = {}) {
  const results = [];
  for (const name of planners) {
    if (signal?.aborted) break;
    onProgress?.(name);
    try {
      results.push({ planner: name, ...(await runToEnd(compareProblem(problem, name), signal, pollMs)) });
    } catch (e) {
      results.push({ planner: name, error: e.message });
    }
  }
  return results;
}

async function runToEnd(problem, signal, pollMs) {
  const started = await api.startRun(problem);
  const cancel = () => api.cancel(started.id).catch(() => {});
  signal?.addEventListener('abort', cancel);
  try {
    for (;;) {
      const s = await api.run(started.id);
      if (!['queued', 'running', 'paused'].includes(s.status))
        return { status: s.status, timeLimit: s.time_limit_s,
                 traj: s.trajectory ?? { solved: false, planning_time_s: s.planning_time_s, message: s.message } };
      await new Promise((resolve) => setTimeout(resolve, pollMs));
    }
  } finally {
    signal?.removeEventListener('abort', cancel);
  }
}

export function renderCompareTable(table, results) {
  const row = (cells) => `<tr>${cells.map((c) => `<td>${c}</td>`).join('')}</tr>`;
  // A server message is text: "<" or "&" in it must show, not become markup.
  const text = (x) => String(x).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
  const f = (x, d = 3) => (typeof x === 'number' ? x.toFixed(d) : '—');
  const outcome = (r) => (r.error ? `error: ${text(r.error)}` : r.status === 'cancelled' ? 'cancelled' : r.traj.solved ? 'yes' : 'no');
  table.innerHTML = '<tr><th></th><th>planner</th><th>time (s)</th><th>limit (s)</th><th>length (m)</th><th>solved</th><th>avg speed (m/s)</th><th>avg jerk (m/s³)</th></tr>' +
    results.map((r) => {
      const m = r.traj?.metrics ?? {};
      const swatch = `<span class="swatch" style="background:${plannerColour(r.planner)}"></span>`;
      return row([swatch, text(r.planner), f(r.traj?.planning_time_s), f(r.timeLimit, 1), f(m.length_m, 2), outcome(r),
                  f(m.avg_speed, 2), f(m.avg_jerk, 2)]);
    }).join('');
}
