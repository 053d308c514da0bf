// The run's logged signals against time, redrawn as rows arrive (uPlot). The
// checkboxes choose the columns; the plot's container says how many rows it holds
// (data-rows), which the browser tests read.
import React, { useEffect, useRef } from 'react';
import uPlot from 'uplot';

const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];

export function Plot({ run, shown, onShownChange }) {
  const box = useRef(null), chart = useRef(null);
  const columns = run ? run.columns : [];
  const key = columns.join(',') + '|' + shown.join(',');
  useEffect(() => {
    if (!box.current || columns.length === 0) return undefined;
    const series = [{ label: 'time [s]' }, ...shown.map((name, i) => ({
      label: `${name} [${run.units[columns.indexOf(name)] || '-'}]`, stroke: colours[i % colours.length], width: 1.5,
    }))];
    chart.current = new uPlot({ width: box.current.clientWidth || 600, height: 200, series, scales: { x: { time: false } } },
                              data(run, shown), box.current);
    return () => { chart.current.destroy(); chart.current = null; };
  }, [key]);
  useEffect(() => {
    if (chart.current && run) chart.current.setData(data(run, shown));
  }, [run && run.rows.length, key]);
  return (
    <div className="plot">
      <div className="columns">
        {columns.slice(1).map((c) => (
          <label key={c}>
            <input type="checkbox" checked={shown.includes(c)} data-testid={`show-${c}`}
                   onChange={(e) => onShownChange(e.target.checked ? [...shown, c] : shown.filter((s) => s !== c))} />
            {c}
          </label>
        ))}
      </div>
      <div ref={box} className="plot-area" data-testid="plot" data-rows={run ? run.rows.length : 0} />
    </div>
  );
}

function data(run, shown) {
  const time = run.rows.map((r) => r[0]);
  return [time, ...shown.map((name) => {
    const c = run.columns.indexOf(name);
    return run.rows.map((r) => r[c]);
  })];
}
