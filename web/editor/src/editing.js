// The editor's state changes, as pure functions of the state {parameters, blocks,
// wires} of one level (the top, or a subsystem type's inside: levels.js).
import { defineEdits, definesOf } from './levels.js';

// The block a wire end names: "a.p" and "a" both name a.
export const blockOf = (spec) => spec.split('.')[0];

export function uniqueName(state, type) {
  // (state: any level; its own ports' names are taken too)
  const stem = type.replace(/[^A-Za-z0-9_]/g, '').replace(/^[0-9]+/, '').toLowerCase() || 'block';
  const taken = new Set([...state.blocks.map((b) => b.name), ...(state.inports || []).map((p) => p.name),
                         ...(state.outports || []).map((p) => p.name)]);
  for (let n = 1; ; ++n) if (!taken.has(stem + n)) return stem + n;
}

export function addBlock(state, block) {
  return { ...state, blocks: [...state.blocks, block] };
}

export function replaceBlock(state, block) {
  return { ...state, blocks: state.blocks.map((b) => (b.name === block.name ? block : b)) };
}

// Removes the blocks and every wire end on them.
export function removeBlocks(state, names) {
  const gone = new Set(names);
  const wires = state.wires
    .filter((w) => !gone.has(blockOf(w.from)))
    .map((w) => ({ ...w, to: w.to.filter((t) => !gone.has(blockOf(t))) }))
    .filter((w) => w.to.length > 0);
  return { ...state, blocks: state.blocks.filter((b) => !gone.has(b.name)), wires };
}

// Wires output `from` to input `to`; an input takes one wire, so any other into it goes.
export function connect(state, from, to) {
  const wires = state.wires
    .map((w) => ({ ...w, to: w.to.filter((t) => t !== to) }))
    .filter((w) => w.to.length > 0);
  return { ...state, wires: [...wires, { from, to: [to] }] };
}

export function disconnect(state, from, to) {
  const wires = state.wires
    .map((w) => (w.from === from ? { ...w, to: w.to.filter((t) => t !== to) } : w))
    .filter((w) => w.to.length > 0);
  return { ...state, wires };
}

export function setParameter(state, name, value) {
  return { ...state, parameters: state.parameters.map((p) => (p.name === name ? { ...p, value } : p)) };
}

export function moveBlock(state, name, position) {
  return replaceBlock(state, {
    ...state.blocks.find((b) => b.name === name), x: Math.round(position.x), y: Math.round(position.y),
  });
}

// What the server's edits take (tools/serve/diagram_edits.h, edit_session.h): no
// ports, no lines; every subsystem type the editor holds, as it stands (the server
// changes only what differs from the files).
export function editsOf(state) {
  return {
    parameters: state.parameters.map(({ name, value, unit, doc }) => ({ name, value, unit, doc })),
    blocks: state.blocks.map(({ name, type, kind, params, x, y }) => ({ name, type, kind, params, x, y })),
    wires: state.wires.map(({ from, to }) => ({ from, to })),
    logs: state.logs.map(({ signal, as, unit }) => ({ signal, as: as || '', unit: unit || '' })),
    simulation: state.simulation,
    defines: Object.values(state.defines).map(defineEdits),
  };
}

// The state of a diagram as the server shows it.
export function stateOf(view) {
  return {
    parameters: view.parameters.map(({ name, value, unit, doc }) => ({ name, value, unit, doc })),
    blocks: view.top.blocks,
    wires: view.top.wires.map(({ from, to }) => ({ from, to })),
    logs: view.top.logs.map(({ signal, as, unit }) => ({ signal, as, unit })),
    simulation: { ...view.simulation },
    defines: definesOf(view),
  };
}

// The loader's messages by node id at the level shown: the top's blocks, or those
// inside the type named `typeName`.
export function errorsByNode(validation, typeName) {
  const out = {};
  for (const e of (validation && validation.errors) || [])
    if ((e.element === 'block' || e.element === 'subsystem') && e.name && (e.define || '') === (typeName || ''))
      out[e.name] = e.message;
  return out;
}
