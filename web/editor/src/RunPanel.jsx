// Run, stop, the parameters' sliders (a change re-runs), the live plot and the
// summary `blocksim run` prints, with its metrics.
import React from 'react';
import { Plot } from './Plot.jsx';

// A slider's range: 0 .. twice the value as the file has it (or -1 .. 1 around 0).
function range(initial) {
  const v = Number(initial);
  if (!Number.isFinite(v) || v === 0) return { min: -1, max: 1, step: 0.01 };
  const lo = Math.min(0, 2 * v), hi = Math.max(0, 2 * v);
  return { min: lo, max: hi, step: (hi - lo) / 200 };
}

export function Sliders({ parameters, initial, onChange, errors }) {
  return (
    <div className="sliders">
      {parameters.map((p) => {
        const numeric = Number.isFinite(Number(p.value)) && p.value.trim() !== '';
        const r = range(initial[p.name] ?? p.value);
        const error = errors.find((e) => e.element === 'param' && e.name === p.name);
        return (
          <div key={p.name} className={error ? 'slider has-error' : 'slider'} title={p.doc}>
            <span className="field-name">{p.name}</span>
            {numeric && (
              <input type="range" min={r.min} max={r.max} step={r.step} value={Number(p.value)}
                     data-testid={`slider-${p.name}`}
                     onChange={(e) => onChange(p.name, e.target.value, false)}
                     onMouseUp={(e) => onChange(p.name, e.target.value, true)}
                     onKeyUp={(e) => onChange(p.name, e.target.value, true)} />
            )}
            <input className="param-text" value={p.value} data-testid={`param-${p.name}`}
                   onChange={(e) => onChange(p.name, e.target.value, false)}
                   onKeyDown={(e) => e.key === 'Enter' && onChange(p.name, e.target.value, true)} />
            <span className="unit">{p.unit}</span>
            {error && <div className="block-error">{error.message}</div>}
          </div>
        );
      })}
    </div>
  );
}

export function RunPanel({ run, running, onRun, onStop, shown, onShownChange }) {
  return (
    <div className="run-panel">
      <div className="run-buttons">
        <button onClick={onRun} data-testid="run">run</button>
        <button onClick={onStop} disabled={!running} data-testid="stop">stop</button>
        <span className="status" data-testid="run-status">{run ? run.status : 'not run'}</span>
      </div>
      <Plot run={run} shown={shown} onShownChange={onShownChange} />
      {run && run.text && <pre className="summary" data-testid="summary">{run.text}</pre>}
      {run && run.error && <pre className="summary has-error" data-testid="run-error">{run.error}</pre>}
    </div>
  );
}
