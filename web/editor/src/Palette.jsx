// The block types of the registry, by library, with their docs, and the subsystem
// types the diagram can instantiate (not the one being edited: a type cannot hold
// itself); a click adds one to the level shown. "new subsystem type" makes an empty
// type and an instance of it.
import React, { useState } from 'react';

export function Palette({ palette, defines, exclude, onAdd, onNewType }) {
  const [filter, setFilter] = useState('');
  const match = (name, doc) => (name + ' ' + doc).toLowerCase().includes(filter.toLowerCase());
  const libraries = {};
  for (const t of palette) if (match(t.type, t.doc)) (libraries[t.library] ||= []).push(t);
  const subsystems = Object.values(defines || {}).filter((d) => d.name !== exclude && match(d.name, d.doc || ''));
  return (
    <div className="palette" data-testid="palette">
      <input placeholder="filter blocks" value={filter} onChange={(e) => setFilter(e.target.value)}
             data-testid="palette-filter" />
      <button className="palette-item new-type" onClick={onNewType} data-testid="new-subsystem">+ new subsystem type</button>
      {subsystems.length > 0 && (
        <details open>
          <summary>subsystems</summary>
          {subsystems.map((d) => (
            <button key={d.name} className="palette-item" title={d.doc} data-testid={`palette-${d.name}`}
                    onClick={() => onAdd({ kind: 'subsystem', type: d.name })}>{d.name}</button>
          ))}
        </details>
      )}
      {Object.entries(libraries).map(([library, types]) => (
        <details key={library} open={!!filter}>
          <summary>{library}</summary>
          {types.map((t) => (
            <button key={t.type} className="palette-item" title={t.doc} data-testid={`palette-${t.type}`}
                    onClick={() => onAdd({ kind: 'block', type: t.type })}>{t.type}</button>
          ))}
        </details>
      ))}
    </div>
  );
}
