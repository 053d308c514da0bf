// The editor: the diagrams under the served folder, the level shown (the top, or a
// subsystem type's inside, by a breadcrumb of instances), the palette, the selected
// block's parameters, the <simulation> and <log> panel, the diagram's parameters
// with sliders, run and stop with the live plot, validate, save, undo and redo.
import React, { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { ReactFlow, Background, Controls } from '@xyflow/react';
import { api } from './api.js';
import { BlockNode, PortNode } from './BlockNode.jsx';
import { Palette } from './Palette.jsx';
import { Inspector } from './Inspector.jsx';
import { RunPanel, Sliders } from './RunPanel.jsx';
import { SimulationPanel } from './SimulationPanel.jsx';
import { Breadcrumb, TypeEditor } from './SubsystemBar.jsx';
import { useRun } from './useRun.js';
import { useHistory } from './history.js';
import { useShortcuts } from './shortcuts.js';
import { buildGraph, portsOf } from './graph.js';
import { layoutDiagram } from './layout.js';
import { useCanvasHandlers } from './canvasHandlers.js';
import * as edit from './editing.js';
import * as lv from './levels.js';
import { isOwnLevel } from './canvasHandlers.js';

const nodeTypes = { block: BlockNode, port: PortNode };

export default function App() {
  const [files, setFiles] = useState([]);
  const [palette, setPalette] = useState([]);
  const [settings, setSettings] = useState([]);
  const [path, setPath] = useState('');
  const [view, setView] = useState(null);
  const history = useHistory();
  const { state, commit, replace } = history;
  const [levelPath, setLevelPath] = useState([]);
  const [initial, setInitial] = useState({});
  const [validation, setValidation] = useState(null);
  const [positions, setPositions] = useState({});
  const [expanded, setExpanded] = useState({});
  const [selection, setSelection] = useState([]);  // node ids, the last one the inspector's
  const [selectedEdge, setSelectedEdge] = useState('');
  const [message, setMessage] = useState('');
  const [saveAs, setSaveAs] = useState('');
  const [shown, setShown] = useState([]);
  const [measured, setMeasured] = useState({});
  const flow = useRef(null);
  const latest = useRef(null);
  const { run, start, stop, running } = useRun();

  const where = useMemo(() => (state ? lv.resolvePath(state, levelPath) : { key: '', trail: [] }), [state, levelPath]);
  const key = where.key;
  const level = state ? lv.levelOf(state, key) : null;
  const types = useMemo(() => (state ? lv.typesByName(state) : {}), [state && state.defines]);
  const typeView = useMemo(() => ({ defines: types }), [types]);
  const own = level ? lv.ownPortsOf(level) : null;
  latest.current = { path, state, key };
  const changeLevel = useCallback((change) => commit((s) => lv.updateLevel(s, latest.current.key, change)), [commit]);

  useEffect(() => {
    api.palette().then(setPalette).catch((e) => setMessage(e.message));
    api.settings().then(setSettings).catch((e) => setMessage(e.message));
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
      history.reset(edit.stateOf(v));
      setLevelPath([]);
      setInitial(Object.fromEntries(v.parameters.map((p) => [p.name, p.value])));
      setValidation(v.validation);
      setExpanded({});
      setSelection([]);
      setMessage('');
      const logged = v.top.logs.map((l) => l.as || l.signal);
      setShown(logged.includes('x') ? logged.filter((c) => c === 'x' || c === 'x_ref') : logged.slice(0, 2));
    } catch (e) {
      setMessage(e.message);
    }
  }, []);

  const goTo = useCallback((trail) => {
    setLevelPath(trail);
    setExpanded({});
    setSelection([]);
  }, []);

  // Lay out again when the level, its blocks or the open subsystems change (not on every edit).
  const structureKey = level ? key + '|' + level.blocks.map((b) => b.name + ':' + b.type).join(',') + '|' +
    JSON.stringify(own) + '|' + Object.values(types).map((d) => d.name + d.inports.length + d.outports.length).join() : '';
  useEffect(() => {
    if (!level || !view) return;
    layoutDiagram(level, typeView, palette, expanded, own).then((p) => {
      setPositions(p);
      setTimeout(() => flow.current && flow.current.fitView({ padding: 0.08 }), 60);
    }).catch((e) => setMessage('layout: ' + e.message));
  }, [view, palette.length, expanded, structureKey]);

  // The loader's verdict on every edit, a moment after the last keystroke.
  const editsText = state ? JSON.stringify(edit.editsOf(state)) : '';
  // A later edit makes a verdict still on its way stale: under load the answers can
  // arrive out of order, and an old one would put back the errors of a fixed edit.
  useEffect(() => {
    if (!state || !path) return undefined;
    let current = true;
    const timer = setTimeout(() => {
      api.validate(path, edit.editsOf(state)).then((v) => {
        if (!current) return;
        setValidation(v);
        replace((s) => withServerPorts(s, v.view));
      }).catch((e) => { if (current) setMessage(e.message); });
    }, 300);
    return () => {
      current = false;
      clearTimeout(timer);
    };
  }, [editsText]);

  const typeName = key ? level.name : '';
  const errors = useMemo(() => edit.errorsByNode(validation, typeName), [validation, typeName]);
  const selected = selection.length ? selection[selection.length - 1] : '';
  const graph = useMemo(() => {
    if (!level || !view) return { nodes: [], edges: [] };
    const g = buildGraph(level, typeView, palette, errors, positions, expanded, own);
    for (const n of g.nodes) {
      n.selected = selection.includes(n.id);
      if (measured[n.id]) n.measured = measured[n.id];
      if (n.data) n.data.onToggle = (id) => setExpanded((e) => ({ ...e, [id]: !e[id] }));
    }
    for (const e of g.edges) e.selected = e.id === selectedEdge;
    return g;
  }, [level, typeView, view, palette, errors, positions, expanded, selection, selectedEdge, measured]);

  const { onEdgesChange, onNodesChange, onConnect, onDelete, enter, addFromPalette, newType, group } = useCanvasHandlers({
    changeLevel, commit, setMessage, setPositions, setSelection, setSelectedEdge, setMeasured, flow, latest, levelPath,
    goTo, positions, palette, path, selection,
  });

  const metricsFor = () => {
    const logged = latest.current.state.logs.map((l) => l.as || l.signal);
    return logged.includes('x') && logged.includes('x_ref') ? { set: 'step', signal: 'x', reference: 'x_ref' } : undefined;
  };
  const runNow = () => start(latest.current.path, edit.editsOf(latest.current.state), metricsFor());

  const onParameter = (name, value, commitRun) => {
    commit((s) => edit.setParameter(s, name, value));
    if (commitRun) setTimeout(runNow, 0);
  };

  const save = async () => {
    try {
      const r = await api.save(path, edit.editsOf(state), saveAs || path);
      const libs = r.libraries && r.libraries.length ? ` and ${r.libraries.join(', ')}` : '';
      setMessage(`saved ${r.saved}${libs}` + (r.validation.ok ? '' : ' (it does not load yet: see the messages)'));
      replace(lv.rekeyed);
      if (r.saved !== path) setFiles((await api.diagrams()).diagrams);
    } catch (e) {
      setMessage('save failed: ' + e.message);
    }
  };

  useShortcuts({ undo: history.undo, redo: history.redo });

  const block = level && level.blocks.find((b) => b.name === selected);
  const blockError = validation && (validation.errors || []).find((e) => e.name === selected && (e.define || '') === typeName);
  const globalErrors = ((validation && validation.errors) || []).filter(
    (e) => !(e.name && errors[e.name]) && e.element !== 'simulation' && !(e.element === 'param' && !e.define));
  const signals = state ? lv.signalsOf(state, (b) => portsOf(b, typeView, palette)) : [];
  const canGroup = selection.filter(isOwnLevel).length > 0;

  return (
    <div className="app">
      <header>
        <strong>blocksim</strong>
        <select value={path} onChange={(e) => open(e.target.value)} data-testid="diagram-list">
          {files.map((f) => <option key={f} value={f}>{f}</option>)}
        </select>
        <input className="save-as" value={saveAs} onChange={(e) => setSaveAs(e.target.value)} data-testid="save-as" />
        <button onClick={save} data-testid="save">save</button>
        <button onClick={history.undo} disabled={!history.canUndo} data-testid="undo" title="Ctrl+Z">undo</button>
        <button onClick={history.redo} disabled={!history.canRedo} data-testid="redo" title="Ctrl+Shift+Z, Ctrl+Y">redo</button>
        <button onClick={group} disabled={!canGroup} data-testid="group"
                title="the selected blocks become a new subsystem type and one instance of it">group into subsystem</button>
        <span className={validation && validation.ok ? 'verdict ok' : 'verdict bad'} data-testid="verdict">
          {validation ? (validation.ok ? 'loads' : 'does not load') : ''}
        </span>
        <span className="message" data-testid="message">{message}</span>
      </header>
      {/* always there: the grid's second row */}
      <div className="errors" data-testid="errors">{globalErrors.map((e, i) => <div key={i}>{e.message}</div>)}</div>
      <main>
        <aside className="left">
          <Palette palette={palette} defines={types} exclude={typeName} onAdd={addFromPalette} onNewType={newType} />
        </aside>
        <section className="canvas" data-testid="canvas">
          {view && <Breadcrumb diagram={view.name} trail={where.trail} onGo={(n) => goTo(levelPath.slice(0, n))} />}
          {key && (
            <TypeEditor def={level} diagram={path} instances={lv.countInstances(state, level.name)}
                        onRename={(name) => commit((s) => lv.renameType(s, key, name))}
                        onPort={(side, o, n) => commit((s) => lv.changePort(s, key, side, o, n))}
                        onAddPort={(side) => changeLevel((l) => ({ ...l, [side]: [...l[side], { name: edit.uniqueName(l, side === 'inports' ? 'in' : 'out'), unit: '', doc: '' }] }))}
                        onParameters={(parameters) => changeLevel((l) => ({ ...l, parameters }))} />
          )}
          <div className="flow">
            <ReactFlow nodes={graph.nodes} edges={graph.edges} nodeTypes={nodeTypes} onInit={(f) => { flow.current = f; }}
                       onNodesChange={onNodesChange} onEdgesChange={onEdgesChange} onConnect={onConnect}
                       onDelete={onDelete} deleteKeyCode={['Delete', 'Backspace']}
                       onNodeDoubleClick={(e, n) => n.data && n.data.block && n.data.block.kind === 'subsystem' && enter(n.id)}
                       zoomOnDoubleClick={false} onPaneClick={() => setSelection([])} minZoom={0.1} fitView>
              <Background />
              <Controls />
            </ReactFlow>
          </div>
        </section>
        <aside className="right">
          <Inspector block={block} palette={palette} defines={types} error={blockError}
                     onChange={(b) => changeLevel((l) => edit.replaceBlock(l, b))}
                     onEnter={() => enter(selected)}
                     onDelete={() => { changeLevel((l) => edit.removeBlocks(l, [selected])); setSelection([]); }} />
          {state && <Sliders parameters={state.parameters} initial={initial} onChange={onParameter}
                             errors={((validation && validation.errors) || []).filter((e) => !e.define)} />}
          {state && <SimulationPanel settings={settings} simulation={state.simulation} logs={state.logs} signals={signals}
                                     errors={(validation && validation.errors) || []}
                                     onSimulation={(simulation) => commit((s) => ({ ...s, simulation }))}
                                     onLogs={(logs) => commit((s) => ({ ...s, logs }))} />}
        </aside>
      </main>
      <footer>
        <RunPanel run={run} running={running} onRun={runNow} onStop={stop} shown={shown} onShownChange={setShown} />
      </footer>
    </div>
  );
}

// The ports the server computed for each block (they may follow its parameters), at
// the top and inside every type.
function withServerPorts(state, view) {
  if (!view) return state;
  const update = (blocks, serverBlocks) => {
    const ports = Object.fromEntries((serverBlocks || []).map((b) => [b.name, b.ports]));
    let changed = false;
    const next = blocks.map((b) => {
      const p = ports[b.name];
      if (!p || JSON.stringify(p) === JSON.stringify(b.ports)) return b;
      changed = true;
      return { ...b, ports: p };
    });
    return changed ? next : blocks;
  };
  let next = state;
  const top = update(state.blocks, view.top.blocks);
  if (top !== state.blocks) next = { ...next, blocks: top };
  for (const [k, d] of Object.entries(state.defines)) {
    const server = view.defines[d.name];
    const blocks = server ? update(d.blocks, server.blocks) : d.blocks;
    if (blocks !== d.blocks) next = lv.updateLevel(next, k, (l) => ({ ...l, blocks }));
  }
  return next;
}
