// The answer of a run for people: each metric once, with its unit and a sensible number of
// digits (38.4 m, not 38.400000000000006), or the planner's message when it did not solve.
const METRICS = [
  ['length_m', 'length', (x) => `${x.toFixed(1)} m`],
  ['duration_s', 'duration', (x) => `${x.toFixed(1)} s`],
  ['avg_speed', 'mean speed', (x) => `${x.toFixed(2)} m/s`],
  ['min_clearance_m', 'min clearance', (x) => `${x.toFixed(2)} m`],
  ['avg_jerk', 'mean jerk', (x) => `${x.toFixed(2)} m/s³`],
];

// [label, text] pairs for a run's done message.
export function resultLines(done) {
  if (!done) return [];
  const lines = [['planning time', `${(done.planning_time_s ?? 0).toFixed(3)} s`]];
  if (done.solved) {
    const m = done.trajectory?.metrics ?? {};
    for (const [key, label, f] of METRICS) if (typeof m[key] === 'number') lines.push([label, f(m[key])]);
  }
  return lines;
}

export function renderResult(el, done) {
  el.replaceChildren();
  for (const [label, text] of resultLines(done)) {
    const div = document.createElement('div');
    div.append(Object.assign(document.createElement('dt'), { textContent: label }),
               Object.assign(document.createElement('dd'), { textContent: text }));
    el.append(div);
  }
  if (done && !done.solved && done.message) el.append(Object.assign(document.createElement('dd'), { className: 'message', textContent: done.message }));
}
