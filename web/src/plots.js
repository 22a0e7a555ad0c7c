// Plots of the returned trajectory over time: speed, the turning state (yaw rate, or the
// bicycle's steering angle) and jerk (the norm of the third difference of position / dt^3,
// the metric of trajectory_metrics.hpp), with uPlot (from npm, see package.json).
import uPlot from '../vendor/uPlot.esm.js';

let charts = [];

export function series(traj) {
  const dt = traj.dt, s = traj.states, quad = traj.model === 'quadrotor';
  const t = s.map((_, k) => k * dt);
  const speed = s.map((x) => (quad ? Math.hypot(x[4], x[5], x[6]) : Math.abs(x[3])));
  const turn = s.map((x) => (quad ? x[7] : x[4]));
  const p = s.map((x) => (quad ? [x[0], x[1], x[2]] : [x[0], x[1], 0]));
  const jerk = t.map((_, k) => {
    if (k + 3 >= p.length) return null;
    const d = [0, 1, 2].map((i) => p[k + 3][i] - 3 * p[k + 2][i] + 3 * p[k + 1][i] - p[k][i]);
    return Math.hypot(...d) / dt ** 3;
  });
  const turnLabel = traj.model === 'bicycle' ? 'steering angle (rad)' : 'yaw rate (rad/s)';
  return { t, speed, turn, jerk, turnLabel };
}

export function drawPlots(container, traj) {
  for (const c of charts) c.destroy();
  charts = [];
  container.replaceChildren();
  if (!traj?.states?.length) return;
  const d = series(traj);
  for (const [label, values, colour] of [['speed (m/s)', d.speed, '#1f77b4'], [d.turnLabel, d.turn, '#2ca02c'],
                                         ['jerk (m/s³)', d.jerk, '#d62728']]) {
    const div = document.createElement('div');
    div.dataset.plot = label;
    container.append(div);
    // As wide as the panel beside the map allows, up to 380 px.
    charts.push(new uPlot({ width: Math.max(240, Math.min(380, container.clientWidth || 380)), height: 110, legend: { show: false }, scales: { x: { time: false } },
                            series: [{ label: 't (s)' }, { label, stroke: colour, width: 1.5 }],
                            axes: [{}, { label, size: 50 }] }, [d.t, values], div));
  }
}
