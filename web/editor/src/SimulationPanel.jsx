// The diagram's <simulation> settings (the server's list: units, defaults and the
// solvers' names; the loader checks the values, its message is shown at the field)
// and its <log>s: which signals, under which column names, in which order.
import React from 'react';

function SettingField({ setting, value, error, onChange }) {
  const id = `sim-${setting.name}`;
  return (
    <label className={error ? 'field has-error' : 'field'} title={setting.doc}>
      <span className="field-name">{setting.name}</span>
      {setting.choices ? (
        <select value={value ?? ''} onChange={(e) => onChange(e.target.value)} data-testid={id}>
          <option value="">({setting.default})</option>
          {setting.choices.map((c) => <option key={c} value={c}>{c}</option>)}
        </select>
      ) : (
        <input value={value ?? ''} placeholder={setting.default} onChange={(e) => onChange(e.target.value)} data-testid={id} />
      )}
      <span className="unit">{setting.unit}</span>
      {error && <div className="block-error" data-testid={`error-${id}`}>{error.message}</div>}
    </label>
  );
}

export function SimulationPanel({ settings, simulation, logs, signals, errors, onSimulation, onLogs }) {
  const set = (name, value) => {
    const next = { ...simulation };
    if (value === '') delete next[name];
    else next[name] = value;
    onSimulation(next);
  };
  const setLog = (i, field, value) => onLogs(logs.map((l, j) => (j === i ? { ...l, [field]: value } : l)));
  const move = (i, by) => {
    const next = [...logs];
    const [l] = next.splice(i, 1);
    next.splice(i + by, 0, l);
    onLogs(next);
  };
  const unlogged = signals.find((s) => !logs.some((l) => l.signal === s)) || signals[0] || '';
  const shown = settings.filter((s) => ['solver', 't_end', 'rtol', 'atol', 'output_interval', 'max_step'].includes(s.name) ||
                                       simulation[s.name] !== undefined);
  return (
    <div className="simulation-panel" data-testid="simulation-panel">
      <h3>simulation</h3>
      {shown.map((s) => (
        <SettingField key={s.name} setting={s} value={simulation[s.name]} onChange={(v) => set(s.name, v)}
                      error={errors.find((e) => e.element === 'simulation' && e.param === s.name)} />
      ))}
      <h3>logged signals <small>(the CSV's columns, in this order)</small></h3>
      {logs.map((l, i) => (
        <div key={i} className="log-row" data-testid={`log-${i}`}>
          <select value={l.signal} onChange={(e) => setLog(i, 'signal', e.target.value)} data-testid={`log-signal-${i}`}>
            {[...new Set([l.signal, ...signals])].map((s) => <option key={s} value={s}>{s}</option>)}
          </select>
          <input value={l.as || ''} placeholder="column" size={6} onChange={(e) => setLog(i, 'as', e.target.value)}
                 data-testid={`log-as-${i}`} />
          <input value={l.unit || ''} placeholder="unit" size={4} onChange={(e) => setLog(i, 'unit', e.target.value)} />
          <button disabled={i === 0} onClick={() => move(i, -1)} title="earlier column">↑</button>
          <button disabled={i === logs.length - 1} onClick={() => move(i, 1)} title="later column">↓</button>
          <button onClick={() => onLogs(logs.filter((_, j) => j !== i))} data-testid={`log-remove-${i}`}>✕</button>
        </div>
      ))}
      <button onClick={() => onLogs([...logs, { signal: unlogged, as: '', unit: '' }])} data-testid="log-add">+ log a signal</button>
    </div>
  );
}
