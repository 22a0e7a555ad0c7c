// Downloads: the trajectory (the server's JSON, or CSV with one row per state), the run's
// tree (GET /api/runs/{id}/tree), and a PNG of the map view.
export function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

export function trajectoryCsv(traj, stateNames, controlNames) {
  const rows = [['t', ...stateNames, ...controlNames].join(',')];
  traj.states.forEach((s, k) => {
    const u = traj.controls[k] ?? controlNames.map(() => '');
    rows.push([(k * traj.dt).toFixed(3), ...s, ...u].join(','));
  });
  return rows.join('\n') + '\n';
}

export function exportTrajectoryJson(traj, id) {
  download(`trajectory-${id}.json`, new Blob([JSON.stringify(traj, null, 1)], { type: 'application/json' }));
}

export function exportTrajectoryCsv(traj, id, model) {
  download(`trajectory-${id}.csv`, new Blob([trajectoryCsv(traj, model.state_names, model.control_names)], { type: 'text/csv' }));
}

export async function exportTree(id) {
  const res = await fetch(`/api/runs/${id}/tree`);
  download(`tree-${id}.json`, await res.blob());
}

export function exportPng(canvas, name) {
  canvas.toBlob((blob) => download(`${name}.png`, blob), 'image/png');
}
