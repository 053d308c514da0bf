// One block or subsystem: its name and type, its input ports on the left and its
// outputs on the right (each a handle to wire), the loader's message when it names
// this block, and for a subsystem the button that opens its inside.
import React from 'react';
import { Handle, Position } from '@xyflow/react';
import { handleTop, nodeHeight } from './graph.js';

export function BlockNode({ data, selected }) {
  const { block, ports, error, open } = data;
  const classes = ['block', block.kind, error ? 'has-error' : '', selected ? 'selected' : '', open ? 'open' : ''];
  return (
    <div className={classes.join(' ')} data-testid={`node-${data.path}`} title={block.type}
         style={open ? undefined : { height: nodeHeight(ports) }}>
      <div className="block-title">
        {block.kind === 'subsystem' && (
          <button className="expand nodrag" data-testid={`expand-${data.path}`}
                  onClick={(e) => { e.stopPropagation(); data.onToggle && data.onToggle(data.path); }}>
            {open ? '▾' : '▸'}
          </button>
        )}
        <span className="block-name">{block.name}</span>
        <span className="block-type">{block.type}</span>
      </div>
      {ports.inputs.map((p, i) => (
        <React.Fragment key={'in' + p.name}>
          <Handle type="target" position={Position.Left} id={'in:' + p.name} style={{ top: handleTop(i) }}
                  data-testid={`handle-${data.path}-in-${p.name}`} />
          <span className="port-label in" style={{ top: handleTop(i) - 8 }}>{p.name}</span>
        </React.Fragment>
      ))}
      {ports.outputs.map((p, i) => (
        <React.Fragment key={'out' + p.name}>
          <Handle type="source" position={Position.Right} id={'out:' + p.name} style={{ top: handleTop(i) }}
                  data-testid={`handle-${data.path}-out-${p.name}`} />
          <span className="port-label out" style={{ top: handleTop(i) - 8 }}>{p.name}</span>
        </React.Fragment>
      ))}
      {error && <div className="block-error" data-testid={`error-${data.path}`}>{error}</div>}
    </div>
  );
}

// A subsystem's own inport or outport, drawn inside its open frame.
export function PortNode({ data }) {
  const isIn = data.kind === 'inport';
  return (
    <div className={'port-node ' + data.kind} data-testid={`node-${data.path}`}>
      {isIn ? <Handle type="source" position={Position.Right} id={'out:' + data.name} data-testid={`handle-${data.path}`} />
            : <Handle type="target" position={Position.Left} id={'in:' + data.name} data-testid={`handle-${data.path}`} />}
      {data.name}
    </div>
  );
}
