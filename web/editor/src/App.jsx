// The editor: the diagrams under the served folder, the diagram drawn (subsystems
// open in place), the palette, the selected block's parameters, the diagram's
// parameters with sliders, run and stop with the live plot, validate and save.
import React, { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { ReactFlow, Background, Controls } from '@xyflow/react';
import { api } from './api.js';
import { BlockNode, PortNode } from './BlockNode.jsx';
import { Palette } from './Palette.jsx';
import { Inspector } from './Inspector.jsx';
import { RunPanel, Sliders } from './RunPanel.jsx';
import { useRun } from './useRun.js';
import { buildGraph } from './graph.js';
import { layoutDiagram } from './layout.js';
import * as edit from './editing.js';

const nodeTypes = { block: BlockNode, port: PortNode };
const isTopLevel = (id) => !id.includes('/') && !id.includes('@');

export default function App() {
  const [files, setFiles] = useState([]);
  const [palette, setPalette] = useState([]);
  const [path, setPath] = useState('');
  const [view, setView] = useState(null);
  const [state, setState] = useState(null);
  const [initial, setInitial] = useState({});
  const [validation, setValidation] = useState(null);
  const [positions, setPositions] = useState({});
  const [expanded, setExpanded] = useState({});
  const [selected, setSelected] = useState('');
  const [selectedEdge, setSelectedEdge] = useState('');
  const [message, setMessage] = useState('');
  const [saveAs, setSaveAs] = useState('');
  const [shown, setShown] = useState([]);
  const [measured, setMeasured] = useState({});  // node sizes React Flow measured
  const flow = useRef(null);
  const latest = useRef(null);
  latest.current = { path, state, view };
  const { run, start, stop, running } = useRun();

  useEffect(() => {
    api.palette().then(setPalette).catch((e) => setMessage(e.message));
    api.diagrams().then((d) => {
      setFiles(d.diagrams);
      const wanted = new URLSearchParams(window.location.search).get('diagram');
      if (wanted || d.diagrams.length) open(wanted || d.diagrams[0]);
    }).catch((e) => setMessage(e.message));
  }, []);

  const open = useCallback(async (file) => {
    try {
      const v = await api.diagram(file);
      setPath(file);
      setSaveAs(file);
      setView(v);
      setState(edit.stateOf(v));
      setInitial(Object.fromEntries(v.parameters.map((p) => [p.name, p.value])));
      setValidation(v.validation);
      setExpanded({});
      setSelected('');
      setMessage('');
      const logged = v.top.logs.map((l) => l.as || l.signal);
      setShown(logged.includes('x') ? logged.filter((c) => c === 'x' || c === 'x_ref') : logged.slice(0, 2));
    } catch (e) {
      setMessage(e.message);
    }
  }, []);

  // Lay out again when the diagram or the open subsystems change (not on every edit).
  const structureKey = state ? state.blocks.map((b) => b.name + ':' + b.type).join(',') : '';
  useEffect(() => {
    if (!state || !view) return;
    layoutDiagram(state, view, palette, expanded).then((p) => {
      setPositions(p);
      setTimeout(() => flow.current && flow.current.fitView({ padding: 0.08 }), 60);
    }).catch((e) => setMessage('layout: ' + e.message));
  }, [view, palette.length, expanded, structureKey]);

  // The loader's verdict on every edit, a moment after the last keystroke.
  useEffect(() => {
    if (!state || !path) return undefined;
    const timer = setTimeout(() => {
      api.validate(path, edit.editsOf(state)).then((v) => {
        setValidation(v);
        setState((s) => withServerPorts(s, v.view));
      }).catch((e) => setMessage(e.message));
    }, 300);
    return () => clearTimeout(timer);
  }, [state && JSON.stringify(edit.editsOf(state))]);

  const errors = useMemo(() => edit.errorsByNode(validation), [validation]);
  const graph = useMemo(() => {
    if (!state || !view) return { nodes: [], edges: [] };
    const g = buildGraph(state, view, palette, errors, positions, expanded);
    for (const n of g.nodes) {
      n.selected = n.id === selected;
      if (measured[n.id]) n.measured = measured[n.id];
      if (n.data) n.data.onToggle = (id) => setExpanded((e) => ({ ...e, [id]: !e[id] }));
    }
    for (const e of g.edges) e.selected = e.id === selectedEdge;
    return g;
  }, [state, view, palette, errors, positions, expanded, selected, selectedEdge, measured]);

  const onEdgesChange = useCallback((changes) => {
    for (const c of changes) if (c.type === 'select') setSelectedEdge((old) => (c.selected ? c.id : old === c.id ? '' : old));
  }, []);

  const onNodesChange = useCallback((changes) => {
    for (const c of changes) {
      if (c.type === 'position' && c.position) setPositions((p) => ({ ...p, [c.id]: c.position }));
      if (c.type === 'position' && c.dragging === false && isTopLevel(c.id))
        setState((s) => edit.moveBlock(s, c.id, latestPosition(c, flow.current)));
      if (c.type === 'select') setSelected((old) => (c.selected ? c.id : old === c.id ? '' : old));
      if (c.type === 'dimensions' && c.dimensions) setMeasured((m) => ({ ...m, [c.id]: c.dimensions }));
    }
  }, []);

  const onConnect = useCallback(({ source, sourceHandle, target, targetHandle }) => {
    if (!isTopLevel(source) || !isTopLevel(target)) return setMessage('wires inside a subsystem are edited in its own file');
    setState((s) => edit.connect(s, `${source}.${sourceHandle.slice(4)}`, `${target}.${targetHandle.slice(3)}`));
  }, []);

  const onEdgesDelete = useCallback((gone) => {
    setState((s) => gone.filter((e) => e.data && e.data.editable).reduce((st, e) => edit.disconnect(st, e.data.from, e.data.to), s));
  }, []);
  const onNodesDelete = useCallback((gone) => {
    setState((s) => edit.removeBlocks(s, gone.map((n) => n.id).filter(isTopLevel)));
  }, []);

  const addFromPalette = useCallback(({ kind, type }) => {
    setState((s) => {
      const name = edit.uniqueName(s, type);
      const spot = freeSpot(positions);
      setSelected(name);
      return edit.addBlock(s, { name, type, kind, params: {}, x: spot.x, y: spot.y });
    });
  }, [positions]);

  const metricsFor = () => {
    const logged = view.top.logs.map((l) => l.as || l.signal);
    return logged.includes('x') && logged.includes('x_ref') ? { set: 'step', signal: 'x', reference: 'x_ref' } : undefined;
  };
  const runNow = () => start(latest.current.path, edit.editsOf(latest.current.state), metricsFor());

  const onParameter = (name, value, commit) => {
    setState((s) => edit.setParameter(s, name, value));
    if (commit) setTimeout(() => start(latest.current.path, edit.editsOf(latest.current.state), metricsFor()), 0);
  };

  const save = async () => {
    try {
      const r = await api.save(path, edit.editsOf(state), saveAs || path);
      setMessage(`saved ${r.saved}` + (r.validation.ok ? '' : ' (it does not load yet: see the messages)'));
      if (r.saved !== path) {
        setFiles((await api.diagrams()).diagrams);
      }
    } catch (e) {
      setMessage('save failed: ' + e.message);
    }
  };

  const block = state && state.blocks.find((b) => b.name === selected);
  const blockError = validation && (validation.errors || []).find((e) => e.name === selected);
  const globalErrors = ((validation && validation.errors) || []).filter((e) => !e.name || !errors[e.name]);

  return (
    <div className="app">
      <header>
        <strong>blocksim</strong>
        <select value={path} onChange={(e) => open(e.target.value)} data-testid="diagram-list">
          {files.map((f) => <option key={f} value={f}>{f}</option>)}
        </select>
        <input className="save-as" value={saveAs} onChange={(e) => setSaveAs(e.target.value)} data-testid="save-as" />
        <button onClick={save} data-testid="save">save</button>
        <span className={validation && validation.ok ? 'verdict ok' : 'verdict bad'} data-testid="verdict">
          {validation ? (validation.ok ? 'loads' : 'does not load') : ''}
        </span>
        <span className="message" data-testid="message">{message}</span>
      </header>
      {/* always there: the grid's second row */}
      <div className="errors" data-testid="errors">{globalErrors.map((e, i) => <div key={i}>{e.message}</div>)}</div>
      <main>
        <aside className="left">
          <Palette palette={palette} defines={view && view.defines} onAdd={addFromPalette} />
        </aside>
        <section className="canvas" data-testid="canvas">
          <ReactFlow nodes={graph.nodes} edges={graph.edges} nodeTypes={nodeTypes} onInit={(f) => { flow.current = f; }}
                     onNodesChange={onNodesChange} onEdgesChange={onEdgesChange} onConnect={onConnect} onEdgesDelete={onEdgesDelete}
                     onNodesDelete={onNodesDelete} onPaneClick={() => setSelected('')} minZoom={0.1} fitView>
            <Background />
            <Controls />
          </ReactFlow>
        </section>
        <aside className="right">
          <Inspector block={block} palette={palette} defines={(view && view.defines) || {}} error={blockError}
                     onChange={(b) => setState((s) => edit.replaceBlock(s, b))}
                     onDelete={() => { setState((s) => edit.removeBlocks(s, [selected])); setSelected(''); }} />
          {state && <Sliders parameters={state.parameters} initial={initial} onChange={onParameter}
                             errors={(validation && validation.errors) || []} />}
        </aside>
      </main>
      <footer>
        <RunPanel run={run} running={running} onRun={runNow} onStop={stop} shown={shown} onShownChange={setShown} />
      </footer>
    </div>
  );
}

function latestPosition(change, instance) {
  const node = instance && instance.getNode(change.id);
  return (node && node.position) || change.position || { x: 0, y: 0 };
}

// Below everything drawn so far.
function freeSpot(positions) {
  let bottom = 0, left = 0;
  for (const [id, p] of Object.entries(positions))
    if (isTopLevel(id) && !id.includes('#')) { bottom = Math.max(bottom, p.y); left = Math.min(left, p.x); }
  return { x: left, y: bottom + 140 };
}

// The ports the server computed for each block (they may follow its parameters).
function withServerPorts(state, view) {
  if (!view) return state;
  const ports = Object.fromEntries(view.top.blocks.map((b) => [b.name, b.ports]));
  let changed = false;
  const blocks = state.blocks.map((b) => {
    const p = ports[b.name];
    if (!p || JSON.stringify(p) === JSON.stringify(b.ports)) return b;
    changed = true;
    return { ...b, ports: p };
  });
  return changed ? { ...state, blocks } : state;
}
