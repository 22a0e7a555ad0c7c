// Comparing planners on the current scenario: one synchronous plan per planner (the OMPL
// baselines included, each with its own time budget), a table of the answers' metrics and
// their trajectories overlaid on the map.
import { api } from './api.js';

export const COMPARE_COLOURS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f'];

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

export async function comparePlanners(problem, planners, onProgress) {
  const results = [];
  for (const name of planners) {
    onProgress?.(name);
    const p = compareProblem(problem, name);
    try {
      results.push({ planner: name, traj: await api.plan(p) });
    } catch (e) {
      results.push({ planner: name, error: e.message });
    }
  }
  return results;
}

export function renderCompareTable(table, results) {
  const row = (cells) => `<tr>${cells.map((c) => `<td>${c}</td>`).join('')}</tr>`;
  // A server message is text: "<" or "&" in it must show, not become markup.
  const text = (x) => String(x).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
  const f = (x, d = 3) => (typeof x === 'number' ? x.toFixed(d) : '—');
  table.innerHTML = '<tr><th></th><th>planner</th><th>time (s)</th><th>length (m)</th><th>solved</th><th>avg speed</th><th>avg jerk</th></tr>' +
    results.map((r, i) => {
      const m = r.traj?.metrics ?? {};
      const swatch = `<span class="swatch" style="background:${COMPARE_COLOURS[i % COMPARE_COLOURS.length]}"></span>`;
      return row([swatch, text(r.planner), f(r.traj?.planning_time_s), f(m.length_m), r.error ? `error: ${text(r.error)}` : r.traj.solved ? 'yes' : 'no',
                  f(m.avg_speed), f(m.avg_jerk)]);
    }).join('');
}
