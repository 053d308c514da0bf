// The selected block's parameters as its type declares them (unit, default, doc), or
// a subsystem type's (what this instance sets overrides the type's default), each
// editable; the loader's message for the block under them.
import React from 'react';

function fieldsOf(block, palette, defines) {
  if (block.kind === 'subsystem') {
    const def = defines[block.type];
    return (def ? def.parameters : []).map((p) => ({ name: p.name, unit: p.unit, doc: p.doc, placeholder: p.value }));
  }
  const type = palette.find((t) => t.type === block.type);
  return (type ? type.params : []).map((p) => ({
    name: p.name, unit: p.unit, doc: p.doc, placeholder: p.default === null ? '(required)' : p.default,
  }));
}

export function Inspector({ block, palette, defines, error, onChange, onDelete, onEnter }) {
  if (!block) return <div className="inspector empty">Select a block to edit its parameters.</div>;
  const fields = fieldsOf(block, palette, defines);
  const set = (name, value) => {
    const params = { ...block.params };
    if (value === '') delete params[name];
    else params[name] = value;
    onChange({ ...block, params });
  };
  return (
    <div className="inspector" data-testid="inspector">
      <h3>{block.name} <small>{block.type}</small></h3>
      {fields.map((f) => (
        <label key={f.name} className={error && error.param === f.name ? 'field has-error' : 'field'} title={f.doc}>
          <span className="field-name">{f.name}</span>
          <input value={block.params[f.name] ?? ''} placeholder={f.placeholder}
                 data-testid={`block-param-${f.name}`} onChange={(e) => set(f.name, e.target.value)} />
          <span className="unit">{f.unit}</span>
          <span className="doc">{f.doc}</span>
        </label>
      ))}
      {error && <div className="block-error">{error.message}</div>}
      {block.kind === 'subsystem' && defines[block.type] && (
        <button onClick={onEnter} data-testid="enter-subsystem">edit inside {block.type}</button>
      )}
      <button onClick={onDelete} data-testid="delete-block">delete block</button>
    </div>
  );
}
