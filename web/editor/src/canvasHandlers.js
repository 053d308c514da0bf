// The canvas's handlers: React Flow's changes (moves, selections, sizes), wiring,
// deleting (one undoable step), opening a subsystem, adding from the palette, a new
// empty type and grouping the selection. `ctx` carries the App's state setters.
import { useCallback } from 'react';
import * as edit from './editing.js';
import * as lv from './levels.js';
import { groupIntoSubsystem } from './grouping.js';

// A node of the level shown (not inside an expanded subsystem, not one of its ports).
export const isOwnLevel = (id) => !id.includes('/') && !id.includes('@');

export function useCanvasHandlers(ctx) {
  const { changeLevel, commit, setMessage, setPositions, setSelection, setSelectedEdge, setMeasured, flow, latest,
          levelPath, goTo, positions, palette, path, selection } = ctx;
  const onEdgesChange = useCallback((changes) => {
    for (const c of changes) if (c.type === 'select') setSelectedEdge((old) => (c.selected ? c.id : old === c.id ? '' : old));
  }, []);

  const onNodesChange = useCallback((changes) => {
    for (const c of changes) {
      if (c.type === 'position' && c.position) setPositions((p) => ({ ...p, [c.id]: c.position }));
      if (c.type === 'position' && c.dragging === false && isOwnLevel(c.id))
        changeLevel((l) => edit.moveBlock(l, c.id, latestPosition(c, flow.current)));
      if (c.type === 'select')
        setSelection((old) => (c.selected ? [...old.filter((id) => id !== c.id), c.id] : old.filter((id) => id !== c.id)));
      if (c.type === 'dimensions' && c.dimensions) setMeasured((m) => ({ ...m, [c.id]: c.dimensions }));
    }
  }, [changeLevel]);

  const onConnect = useCallback(({ source, sourceHandle, target, targetHandle }) => {
    const end = (id, handle, prefix) => (id.startsWith(prefix) ? id.slice(prefix.length) : `${id}.${handle}`);
    if (source.includes('/') || target.includes('/'))
      return setMessage('to wire inside a subsystem, open it (double-click it, or "edit inside" in its parameters)');
    changeLevel((l) => edit.connect(l, end(source, sourceHandle.slice(4), '@in:'), end(target, targetHandle.slice(3), '@out:')));
  }, [changeLevel]);

  // One undoable change for a deletion: the blocks and the wires React Flow removes with them.
  const onDelete = useCallback(({ nodes, edges }) => {
    const names = nodes.map((n) => n.id).filter(isOwnLevel);
    const wires = edges.filter((e) => e.data && e.data.editable);
    if (names.length || wires.length)
      changeLevel((l) => edit.removeBlocks(wires.reduce((st, e) => edit.disconnect(st, e.data.from, e.data.to), l), names));
    if (names.length) setSelection([]);
  }, [changeLevel]);

  const enter = useCallback((id) => {
    const node = id.split('/');
    const s = latest.current.state;
    const target = lv.resolvePath(s, [...levelPath, ...node]);
    if (target.trail.length === levelPath.length + node.length) goTo([...levelPath, ...node]);
  }, [levelPath, goTo]);

  const addFromPalette = useCallback(({ kind, type }) => {
    changeLevel((l) => {
      const name = edit.uniqueName(l, type);
      const spot = freeSpot(positions);
      setSelection([name]);
      return edit.addBlock(l, { name, type, kind, params: {}, x: spot.x, y: spot.y });
    });
  }, [positions, changeLevel]);

  const newType = useCallback(() => {
    commit((s) => {
      const name = lv.uniqueTypeName(s, palette);
      const withType = lv.addType(s, lv.emptyType(name, path));
      return lv.updateLevel(withType, latest.current.key, (l) => {
        const spot = freeSpot(positions);
        const instance = edit.uniqueName(l, name);
        setSelection([instance]);
        return edit.addBlock(l, { name: instance, type: name, kind: 'subsystem', params: {}, x: spot.x, y: spot.y });
      });
    });
  }, [commit, palette, path, positions]);

  const group = useCallback(() => {
    const names = selection.filter(isOwnLevel);
    const result = groupIntoSubsystem(latest.current.state, latest.current.key, names, palette, path);
    if (result.error) return setMessage(result.error);
    commit(() => result.state);
    setSelection([result.instance]);
    setMessage(`grouped ${names.length} blocks into ${result.instance} (${result.type})`);
  }, [selection, palette, path, commit]);

  return { onEdgesChange, onNodesChange, onConnect, onDelete, enter, addFromPalette, newType, group };
}

function latestPosition(change, instance) {
  const node = instance && instance.getNode(change.id);
  return (node && node.position) || change.position || { x: 0, y: 0 };
}

// Below everything drawn so far.
function freeSpot(positions) {
  let bottom = 0, left = 0;
  for (const [id, p] of Object.entries(positions))
    if (isOwnLevel(id) && !id.includes('#')) { bottom = Math.max(bottom, p.y); left = Math.min(left, p.x); }
  return { x: left, y: bottom + 140 };
}

