// The server's API (tools/serve/editor_server.h). The token comes from the URL
// `blocksim serve` printed; every request carries it.
const token = new URLSearchParams(window.location.search).get('token') || '';

async function call(method, path, body) {
  const response = await fetch(path, {
    method,
    headers: { 'Content-Type': 'application/json', 'X-Blocksim-Token': token },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const data = await response.json().catch(() => ({ error: `HTTP ${response.status}` }));
  if (!response.ok) throw new Error(data.error || `HTTP ${response.status}`);
  return data;
}

export const api = {
  diagrams: () => call('GET', '/api/diagrams'),
  diagram: (path) => call('GET', `/api/diagram?path=${encodeURIComponent(path)}`),
  palette: () => call('GET', '/api/palette'),
  settings: () => call('GET', '/api/settings'),
  validate: (path, edits) => call('POST', '/api/validate', { path, edits }),
  save: (path, edits, as) => call('POST', '/api/save', { path, edits, as }),
  startRun: (path, edits, metrics) => call('POST', '/api/runs', { path, edits, metrics }),
  stopRun: (id) => call('POST', `/api/runs/${id}/stop`),
  // EventSource cannot set headers: the token goes in the query.
  runEvents: (id) => new EventSource(`/api/runs/${id}/events?token=${encodeURIComponent(token)}`),
};
