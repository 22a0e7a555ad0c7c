// The benchmark view: runs.jsonl files from `bowconnect bench`, summarised as table.md is
// (bench_summary.js), drawn as one bar chart per environment and model (uPlot; time on a log
// axis, since it spans 0.005 s to 60 s) with each planner's success above its bar, and an
// environment × planner table. The metric and the environment filter are part of the
// scenario (state.js), so they travel in the URL with the rest of it.
import uPlot from '../vendor/uPlot.esm.js';
import { state, saveScenarioToUrl } from './state.js';
import { plannerColour } from './compare.js';
import { METRICS, metricById, mergeRuns, summarise, metricValue, bestValue, feasibility, environmentNames,
         filterEnvironments, formatValue } from './bench_summary.js';

const $ = (id) => document.getElementById(id);
// At most this many problems are listed: a wrong file would otherwise fill the page.
const MAX_PROBLEMS = 8;
let summary = null;
let charts = [];

const el = (tag, props = {}, ...children) => {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
};
const option = (value, text) => el('option', { value, textContent: text });

export function initBenchView() {
  const metric = $('bench-metric');
  metric.replaceChildren(...METRICS.map((m) => option(m.id, `${m.label} (${m.unit})`)));
  metric.value = metricById(state.scenario.benchMetric).id;
  fillEnvironments();
  metric.onchange = () => {
    state.scenario.benchMetric = metric.value;
    saveScenarioToUrl();
    render();
  };
  $('bench-env').onchange = () => {
    state.scenario.benchEnv = $('bench-env').value;
    saveScenarioToUrl();
    render();
  };
  $('bench-file').onchange = async () => {
    const files = [...$('bench-file').files];
    if (!files.length) return;
    const read = await Promise.all(files.map(async (f) => ({ name: f.name, text: await f.text() })));
    const merged = mergeRuns(read);
    summary = merged.runs.length ? summarise(merged.runs) : null;
    showLoaded(files.map((f) => f.name), merged);
    fillEnvironments();
    render();
  };
}

function showLoaded(names, { runs, problems, duplicates }) {
  $('bench-message').textContent = `${runs.length} runs from ${names.join(', ')}` +
    (duplicates ? `; ${duplicates} repeated ids ignored (the first record of an id wins, as in bowconnect bench)` : '');
  const shown = problems.slice(0, MAX_PROBLEMS).map((p) => el('li', { textContent: p }));
  if (problems.length > MAX_PROBLEMS) shown.push(el('li', { textContent: `… and ${problems.length - MAX_PROBLEMS} more` }));
  $('bench-problems').replaceChildren(...shown);
}

// The URL's environment stays selectable before (or without) runs that hold it.
function fillEnvironments() {
  const want = state.scenario.benchEnv ?? '';
  const names = summary ? environmentNames(summary) : [];
  if (want && !names.includes(want)) names.push(want);
  $('bench-env').replaceChildren(option('', 'all'), ...names.map((n) => option(n, n)));
  $('bench-env').value = want;
}

function render() {
  for (const c of charts) c.destroy();
  charts = [];
  $('bench-charts').replaceChildren();
  $('bench-table').replaceChildren();
  $('bench-feasibility').replaceChildren();
  if (!summary) return;
  const metric = metricById($('bench-metric').value);
  const envs = filterEnvironments(summary, $('bench-env').value);
  if (!envs.length) {
    $('bench-feasibility').textContent = `no runs for environment ${$('bench-env').value}`;
    return;
  }
  showFeasibility(envs);
  const range = valueRange(envs, metric);
  for (const env of envs) drawChart(env, summary.planners, metric, range);
  renderTable(envs, summary.planners, metric);
}

// Solved runs our own checker rejected must not pass unseen: they are named, in red.
function showFeasibility(envs) {
  const f = feasibility({ environments: envs });
  const crashed = envs.reduce((n, e) => n + e.planners.reduce((m, p) => m + p.crashed, 0), 0);
  const box = $('bench-feasibility');
  box.classList.toggle('bench-warning', f.infeasible.length > 0);
  const ids = f.infeasible.slice(0, 5).join(', ') + (f.infeasible.length > 5 ? ', …' : '');
  box.textContent = `feasible: ${f.verified} of ${f.solved} solved runs pass our checker` +
    (f.infeasible.length ? `; ${f.infeasible.length} do not: ${ids}` : '') + (crashed ? `; ${crashed} runs crashed` : '');
}

// One axis range for every chart, so bars compare across environments too. Room above the
// tallest bar for its label; on the log axis the floor is a whole decade below the shortest
// bar, so even that one has a visible height.
function valueRange(envs, metric) {
  if (metric.id === 'success') return [0, 115];
  const vs = envs.flatMap((e) => e.planners.map((p) => metricValue(p, metric.id))).filter((v) => v > 0);
  if (!vs.length) return metric.log ? [0.01, 100] : [0, 1];
  const hi = Math.max(...vs);
  return metric.log ? [10 ** Math.floor(Math.log10(Math.min(...vs) / 2)), hi * 3] : [0, hi * 1.2];
}

function drawChart(env, planners, metric, [lo, hi]) {
  const ps = planners.map((name) => env.planners.find((p) => p.planner === name));
  const xs = planners.map((_, i) => i);
  const ys = ps.map((p) => metricValue(p, metric.id));
  const colours = planners.map(plannerColour);
  const name = `${env.environment} (${env.model})`;
  const div = el('div', { className: 'bench-chart' });
  div.dataset.env = name;
  div.setAttribute('role', 'img');
  div.setAttribute('aria-label', `${name}: ` + ps.map((p, i) => p && `${planners[i]} ${formatValue(ys[i], metric.id)}, ` +
    `${formatValue(p.successPercent, 'success')} solved`).filter(Boolean).join('; '));
  $('bench-charts').append(el('figure', {}, el('figcaption', { textContent: name }), div));
  const dpr = devicePixelRatio || 1;
  // Success above each bar (or at the baseline where there is none), with ! where some
  // solution failed our checker.
  const annotate = (u) => {
    const ctx = u.ctx;
    ctx.save();
    ctx.font = `${10 * dpr}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ps.forEach((p, i) => {
      if (!p) return;
      const x = u.valToPos(i, 'x', true), y = u.valToPos(ys[i] ?? lo, 'y', true) - 3 * dpr;
      ctx.fillStyle = p.infeasible.length || p.solved === 0 ? '#c00' : '#333';
      ctx.fillText(`${Math.round(p.successPercent)}%${p.infeasible.length ? '!' : ''}`, x, y);
    });
    ctx.restore();
  };
  charts.push(new uPlot({
    width: 380, height: 170, legend: { show: false }, cursor: { show: false },
    scales: {
      x: { time: false, range: [-0.5, planners.length - 0.5] },
      y: metric.log ? { distr: 3, log: 10, range: () => [lo, hi] } : { range: () => [lo, hi] },
    },
    series: [{}, {
      label: metric.label, width: 0, fill: colours[0], points: { show: false },
      paths: uPlot.paths.bars({ size: [0.7, 40], disp: { fill: { unit: 3, values: () => colours } } }),
    }],
    axes: [
      { splits: () => xs, values: (u, splits) => splits.map((i) => planners[i] ?? ''), rotate: -30, size: 50,
        font: '10px system-ui, sans-serif', grid: { show: false } },
      { label: `${metric.label} (${metric.unit})`, size: 55, font: '10px system-ui, sans-serif' },
    ],
    hooks: { draw: [annotate] },
  }, [xs, ys], div));
}

// Rows: environment and model; columns: planners; each cell the metric's median and the
// success rate, the best of the row in bold (as table.md bolds its best).
function renderTable(envs, planners, metric) {
  const table = $('bench-table');
  const showSuccess = metric.id !== 'success';
  table.append(el('caption', { textContent: `${metric.label} (${metric.unit}) over solved runs` +
    (showSuccess ? ' · success over all runs' : '') + '; bold is best per row' }));
  table.append(el('tr', {}, el('th', { textContent: 'environment' }), ...planners.map((p) => el('th', { textContent: p }))));
  for (const env of envs) {
    const best = bestValue(env, metric.id), bestSuccess = bestValue(env, 'success');
    const row = el('tr', {}, el('th', { textContent: `${env.environment} (${env.model})` }));
    row.dataset.env = `${env.environment} (${env.model})`;
    for (const name of planners) {
      const p = env.planners.find((q) => q.planner === name);
      const td = el('td');
      td.dataset.planner = name;
      if (p) {
        const v = metricValue(p, metric.id);
        td.append(strongIf(v !== null && v === best, el('span', { className: 'bench-median', textContent: formatValue(v, metric.id) })));
        if (showSuccess)
          td.append(' ', strongIf(p.successPercent === bestSuccess,
                                  el('span', { className: 'bench-success', textContent: formatValue(p.successPercent, 'success') })));
        if (p.infeasible.length) td.append(' ', el('span', { className: 'bench-warning', textContent: `${p.infeasible.length} infeasible`,
                                                              title: p.infeasible.join('\n') }));
        td.title = `${p.solved} of ${p.runs} runs solved, ${p.verified} verified feasible` + (p.crashed ? `, ${p.crashed} crashed` : '') +
          `; censored median time ${formatValue(p.censoredMedianTime, 'time')} s`;
      }
      row.append(td);
    }
    table.append(row);
  }
}

const strongIf = (bold, node) => (bold ? el('strong', {}, node) : node);
