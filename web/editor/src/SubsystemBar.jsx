// Where the canvas is: the breadcrumb (the diagram > an instance > ...), and inside a
// subsystem type what editing it means (every instance changes, and the file that
// defines it), its name, its own ports and its parameters, each editable.
import React from 'react';

export function Breadcrumb({ diagram, trail, onGo }) {
  return (
    <nav className="breadcrumb" data-testid="breadcrumb">
      <button onClick={() => onGo(0)} data-testid="crumb-0">{diagram}</button>
      {trail.map((t, i) => (
        <React.Fragment key={i}>
          <span className="sep">›</span>
          <button onClick={() => onGo(i + 1)} data-testid={`crumb-${i + 1}`} title={t.type}>
            {t.name} <small>{t.type}</small>
          </button>
        </React.Fragment>
      ))}
    </nav>
  );
}

function PortList({ title, side, ports, onChange, onAdd }) {
  return (
    <div className="port-list">
      <strong>{title}</strong>
      {ports.map((p) => (
        <span key={p.name} className="port-chip">
          <input defaultValue={p.name} size={Math.max(3, p.name.length)} data-testid={`${side}-${p.name}`}
                 onBlur={(e) => e.target.value.trim() && e.target.value.trim() !== p.name && onChange(p.name, e.target.value.trim())}
                 onKeyDown={(e) => e.key === 'Enter' && e.target.blur()} />
          <button title="remove the port, and its wires" onClick={() => onChange(p.name, '')}
                  data-testid={`remove-${side}-${p.name}`}>✕</button>
        </span>
      ))}
      <button onClick={onAdd} data-testid={`add-${side}`}>+</button>
    </div>
  );
}

export function TypeEditor({ def, diagram, instances, onRename, onPort, onAddPort, onParameters }) {
  const where = def.isNew ? 'a new type, saved into this diagram' : `defined in ${def.file}`;
  const shared = !def.isNew && def.file && def.file !== diagram ? `, and in every diagram that includes ${def.file}` : '';
  const setParam = (i, field, value) =>
    onParameters(def.parameters.map((p, j) => (j === i ? { ...p, [field]: value } : p)));
  return (
    <div className="type-editor" data-testid="type-editor">
      <div className="type-warning" data-testid="type-warning">
        Editing the subsystem type <b>{def.name}</b> ({where}): every instance of it changes —{' '}
        <b data-testid="instance-count">{instances}</b> {instances === 1 ? 'instance' : 'instances'} in this diagram{shared}.
      </div>
      <label className="type-name">type name{' '}
        <input key={def.name} defaultValue={def.name} data-testid="type-name"
               onBlur={(e) => e.target.value.trim() && e.target.value.trim() !== def.name && onRename(e.target.value.trim())}
               onKeyDown={(e) => e.key === 'Enter' && e.target.blur()} />
      </label>
      <PortList title="inports" side="inports" ports={def.inports} onChange={(o, n) => onPort('inports', o, n)}
                onAdd={() => onAddPort('inports')} />
      <PortList title="outports" side="outports" ports={def.outports} onChange={(o, n) => onPort('outports', o, n)}
                onAdd={() => onAddPort('outports')} />
      <div className="type-params">
        <strong>parameters</strong> (defaults; an instance may set its own)
        {def.parameters.map((p, i) => (
          <span key={i} className="type-param">
            <input value={p.name} size={6} onChange={(e) => setParam(i, 'name', e.target.value)} data-testid={`type-param-name-${i}`} />
            =<input value={p.value} size={6} onChange={(e) => setParam(i, 'value', e.target.value)} data-testid={`type-param-value-${i}`} />
            <input value={p.unit || ''} size={4} placeholder="unit" onChange={(e) => setParam(i, 'unit', e.target.value)} />
            <button onClick={() => onParameters(def.parameters.filter((_, j) => j !== i))}>✕</button>
          </span>
        ))}
        <button onClick={() => onParameters([...def.parameters, { name: `p${def.parameters.length + 1}`, value: '1', unit: '', doc: '' }])}
                data-testid="add-type-param">+</button>
      </div>
    </div>
  );
}
