// The REST and WebSocket client: the only module that talks to the server.
async function request(method, path, body) {
  const res = await fetch(path, {
    method,
    headers: body ? { 'Content-Type': 'application/json' } : {},
    body: body ? JSON.stringify(body) : undefined,
  });
  const data = res.headers.get('Content-Type')?.includes('json') ? await res.json() : await res.text();
  if (!res.ok) {
    const e = data?.error ?? { message: `HTTP ${res.status}` };
    throw Object.assign(new Error(e.message), { status: res.status, field: e.field, code: e.code });
  }
  return data;
}

export const api = {
  config: () => request('GET', '/api/config'),
  maps: () => request('GET', '/api/maps'),
  map: (name) => request('GET', `/api/maps/${encodeURIComponent(name)}`),
  occupancy: (name) => request('GET', `/api/maps/${encodeURIComponent(name)}/occupancy`),
  mesh: (name, index) => request('GET', `/api/maps/${encodeURIComponent(name)}/obstacles/${index}/mesh`),
  models: () => request('GET', '/api/models'),
  planners: () => request('GET', '/api/planners'),
  plan: (problem) => request('POST', '/api/plan', problem),
  startRun: (problem) => request('POST', '/api/runs', problem),
  run: (id) => request('GET', `/api/runs/${id}`),
  tree: (id) => request('GET', `/api/runs/${id}/tree`),
  control: (id, action) => request('POST', `/api/runs/${id}/${action}`),
  cancel: (id) => request('DELETE', `/api/runs/${id}`),
};

// Opens a run's stream; onMessage gets every event, in order (the server batches them).
export function openStream(wsUrl, id, onMessage, onClose) {
  const ws = new WebSocket(`${wsUrl}/runs/${id}`);
  ws.onmessage = (ev) => {
    const frame = JSON.parse(ev.data);
    for (const m of frame.messages) onMessage(m);
  };
  ws.onclose = (ev) => onClose?.(ev.code);
  return ws;
}
